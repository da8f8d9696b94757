#include "control/impedance_contact.h"

#include <algorithm>

namespace baxter {

ImpedanceContact::ImpedanceContact(const ImpedanceConfig& config) : config_(config) {}

void ImpedanceContact::reset() {
  offset_ = 0.0;
  offset_speed_ = 0.0;
  surface_depth_ = 0.0;
  share_ = 0.0;
  in_contact_ = false;
  drawing_ = false;
}

ContactPhase ImpedanceContact::phase() const {
  if (!drawing_) return ContactPhase::kPenUp;
  return in_contact_ ? ContactPhase::kTouching : ContactPhase::kLanding;
}

void ImpedanceContact::update(bool pen_up, double pressing_force, double depth, double period,
                              double measurement_step) noexcept {
  const ImpedanceConfig& c = config_;
  const double pressing = pressing_force;
  const double dt = period;
  const double dt_force = measurement_step;  // the force loop integrates measurements
  // The normal equilibrium, as a shift of the plan along the normal. Before
  // the pen touches it moves into the paper at the landing speed, at most a
  // little ahead of the pen; in contact it is the force loop's integral,
  // kept as close to the pen (anti-windup).
  const double previous = offset_;
  const double lead = c.equilibrium_lead_max;
  if (pen_up) {
    // Between strokes the plan is shifted to where the pen found the paper
    // (not to the equilibrium, which lies deeper by what the soft spring
    // adds to the set-point).
    if (drawing_ || !c.keep_offset_between_strokes) {
      offset_ = c.keep_offset_between_strokes ? surface_depth_ : 0.0;
    }
    in_contact_ = false;
    // A pen that touches while it should be up is lifted.
    if (pressing > c.contact_force)
      offset_ -= c.force_integral_speed * (pressing - c.contact_force) * dt_force;
  } else {
    if (!in_contact_ && pressing > c.contact_detection_force) {
      // Landed: the landing's lead would press on top of the set-point.
      in_contact_ = true;
      offset_ = depth;
    } else if (in_contact_ && pressing < c.contact_release_force) {
      in_contact_ = false;
    }
    if (in_contact_) {
      offset_ = std::clamp(offset_ + c.force_integral_speed * (c.contact_force - pressing) * dt_force,
                           depth - lead, depth + lead);
      surface_depth_ = depth;
    } else {
      offset_ = std::min(offset_ + c.landing_speed * dt, depth + lead);
    }
  }
  drawing_ = !pen_up;
  offset_ = std::clamp(offset_, -c.height_offset_max, c.height_offset_max);
  // The equilibrium's own speed enters the damping while landing (the pen
  // descends at the landing speed) but not in contact, where it would turn
  // the damping into a proportional force gain of damping times
  // force_integral_speed.
  offset_speed_ = pen_up || !in_contact_ ? (offset_ - previous) / dt : 0.0;
  const double ramp = c.transition_time > 0 ? dt / c.transition_time : 1.0;
  share_ = std::clamp(share_ + (pen_up ? -ramp : ramp), 0.0, 1.0);
}

}  // namespace baxter
