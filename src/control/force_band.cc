#include "control/force_band.h"

#include <algorithm>

namespace baxter {

namespace {

// The drawing task's band (ForceBand's defaults: the velocity controller's),
// not a scenario's gains for a controller that may not be the one running.
ForceBand defaultBand() { return ForceBand(); }

// A band never reaches below no force: a set-point under the tolerance
// gives [0, set-point + tolerance].
ForceBand around(double force) {
  return {std::max(0.0, force - penForceTolerance()), force + penForceTolerance(), true};
}

}  // namespace

double penForceTolerance() {
  const ForceBand band = defaultBand();
  return (band.max - band.min) / 2;
}

ForceBand penForceBand(const ControllerConfig& config) {
  switch (config.type) {
    case ControllerType::kVelocity:
      return {config.velocity.contact_force_min, config.velocity.contact_force_max, true};
    case ControllerType::kImpedance:
      return around(config.impedance.contact_force);
    case ControllerType::kJointTorque:
      return around(config.joint_torque.pen_push_force);
    case ControllerType::kPosition:
      break;
  }
  ForceBand band = defaultBand();
  band.set_by_controller = false;
  return band;
}

}  // namespace baxter
