#include "control/velocity_force_controller.h"

#include <algorithm>

namespace baxter {

double adaptHeightOffset(double offset, double pressing_force, const ForceAdaptiveHeightConfig& config,
                         bool pen_up, double period) {
  const double k = config.height_speed_per_newton * period;  // m/N this tick
  const double force_max = config.contact_force_max - config.force_estimate_margin;
  const double force_min = config.contact_force_min + config.force_estimate_margin;
  if (pressing_force > force_max) {
    offset -= k * (pressing_force - force_max);
  } else if (!pen_up && pressing_force < force_min) {
    offset += k * (force_min - pressing_force);
  }
  return std::clamp(offset, -config.height_offset_max, config.height_offset_max);
}

VelocityForceController::VelocityForceController(const ArmChain& pen_chain, const ControllerConfig& config)
    : GuardedController(pen_chain, config), ik_(pen_chain, config.ik) {}

void VelocityForceController::resetLaw(const RobotState& state) {
  ik_.reset(state.right.position);
  offset_ = 0.0;
}

ControlStatus VelocityForceController::computeLaw(const ControlInput& input, const ArmTerms&,
                                                  const PenForceEstimate& force,
                                                  ControlOutput& output) noexcept {
  const ForceAdaptiveHeightConfig& adapt = config().velocity;
  const bool pen_up = !input.target.drawing;
  const double previous = offset_;
  if (pen_up && !adapt.keep_offset_between_strokes) {
    offset_ = 0.0;
  } else {
    offset_ = adaptHeightOffset(offset_, force.pressingForce(), adapt, pen_up, force.measurementStep());
  }
  // The adapted reference; its feed-forward velocity (eq. 24) includes the
  // shift (not its reset to 0 between strokes).
  const bool shift_moves = !pen_up || adapt.keep_offset_between_strokes;
  const PenTarget target = shiftedIntoThePaper(input.target, input.rMo, offset_,
                                               shift_moves ? (offset_ - previous) / input.period : 0.0);
  if (!ik_.step(target, input.period)) return ControlStatus::kNonFiniteValue;
  output.desired_position = ik_.state().position;
  output.height_offset = offset_;
  output.command.mode = CommandMode::kVelocity;
  output.command.values = ik_.state().velocity;
  return ik_.state().unreachable ? ControlStatus::kUnreachable : ControlStatus::kOk;
}

}  // namespace baxter
