// The impedance controller's contact state machine: where the normal
// equilibrium of the impedance lies, as a shift of the plan along the sheet
// normal (the height offset), and how far the law has gone from its pen-up
// gains to its drawing ones. Phases:
//   pen up   - the target is up: the offset goes back to where the pen last
//              found the paper (keep_offset_between_strokes) or to zero, and
//              a pen that presses anyway is lifted;
//   landing  - drawing, not yet touching: the equilibrium moves into the
//              paper at landing_speed, at most equilibrium_lead_max ahead of
//              the pen (the search for a sheet lower than believed);
//   touching - from a pressing force above contact_detection_force until it
//              falls below contact_release_force: the offset is the force
//              loop's integral, kept within equilibrium_lead_max of the pen
//              (anti-windup).
// The offset is bounded by height_offset_max; the share of the drawing
// gains ramps over transition_time. Plain numbers in and out, no robot.
#pragma once

#include "control/controller_config.h"

namespace baxter {

// The phase a tick ended in.
enum class ContactPhase {
  kPenUp,
  kLanding,
  kTouching,
};

class ImpedanceContact {
 public:
  // The thresholds, speeds and limits are the configuration's.
  explicit ImpedanceContact(const ImpedanceConfig& config);

  // Pen up, no offset, no depth found, the pen-up gains.
  void reset();
  // One tick: whether the target is up, the pressing force (N, positive
  // into the paper), the pen tip's depth beyond the plan along the normal
  // (m), the tick's period and the force estimate's measurement step (s;
  // the force loop integrates measurements, not ticks).
  void update(bool pen_up, double pressing_force, double depth, double period,
              double measurement_step) noexcept;

  // m, the normal equilibrium's shift into the paper.
  double offset() const { return offset_; }
  // m/s, the speed of the shift as the damping is to see it: the offset's
  // own while up or landing, zero while touching (there it would turn the
  // damping into a proportional force gain of damping times
  // force_integral_speed).
  double offsetSpeed() const { return offset_speed_; }
  // 0 with the pen-up gains, 1 with the drawing ones, ramped in between.
  double share() const { return share_; }
  // Whether the pen counts as touching the paper.
  bool inContact() const { return in_contact_; }
  // m, the pen's depth beyond the plan when it last pressed.
  double surfaceDepth() const { return surface_depth_; }
  ContactPhase phase() const;

 private:
  ImpedanceConfig config_;
  double offset_ = 0.0;         // m, into the paper
  double offset_speed_ = 0.0;   // m/s
  double share_ = 0.0;          // 0 pen up, 1 drawing, ramped in between
  double surface_depth_ = 0.0;  // m, the pen's depth beyond the plan when it last pressed
  bool in_contact_ = false;
  bool drawing_ = false;  // the previous tick's target was drawing
};

}  // namespace baxter
