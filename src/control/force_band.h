// The band of pen forces a drawing is judged against: the drawing task's
// own figure, each controller's runs judged around the force it presses
// with.
#pragma once

#include "control/controller_config.h"

namespace baxter {

// A band of pressing forces (N) and where it comes from.
struct ForceBand {
  // N; by default the velocity controller's default band.
  double min = ForceAdaptiveHeightConfig().contact_force_min;
  double max = ForceAdaptiveHeightConfig().contact_force_max;
  // True when the band is around the force the controller itself presses
  // with; false for a controller that sets no force (position), judged
  // against the drawing task's default band instead.
  bool set_by_controller = true;

  bool contains(double force) const { return force >= min && force <= max; }
};

// N: half the width of the velocity controller's default band (Algorithm 4,
// [3.5, 5] N), the tolerance around a set-point when a controller has one
// force instead of a band.
double penForceTolerance();

// The band a controller's runs are judged against:
// - velocity: its own [contact_force_min, contact_force_max] (Algorithm 4);
// - impedance: its set-point contact_force ± penForceTolerance() (never
//   below 0 N);
// - torque: its pen_push_force ± penForceTolerance() (a feed-forward push,
//   not a regulated force, but the one the controller asks for);
// - position: no force is regulated, so the velocity controller's default
//   band, with set_by_controller false.
ForceBand penForceBand(const ControllerConfig& config);

}  // namespace baxter
