#include "control/position_controller.h"

#include <algorithm>

namespace baxter {

PositionController::PositionController(const ArmChain& pen_chain, const ControllerConfig& config)
    : GuardedController(pen_chain, config), ik_(pen_chain, config.ik) {}

void PositionController::start(RobotBackend& robot, const RobotState& state) {
  robot.setPositionSpeedRatio(ArmSide::kRight, config().position.speed_ratio);
  reset(state);
}

void PositionController::resetLaw(const RobotState& state) {
  ik_.reset(state.right.position);
  depth_ = 0.0;
}

ControlStatus PositionController::computeLaw(const ControlInput& input, const ArmTerms&,
                                             const PenForceEstimate&, ControlOutput& output) noexcept {
  const PositionControllerConfig& c = config().position;
  // The press depth, ramped in and out; its rate is the target's too.
  const double wanted = input.target.drawing ? c.press_depth : 0.0;
  const double previous = depth_;
  depth_ = rampTowards(depth_, wanted, c.press_depth, c.press_ramp_time, input.period);
  const PenTarget target =
      shiftedIntoThePaper(input.target, input.rMo, depth_, (depth_ - previous) / input.period);
  if (!ik_.step(target, input.period)) return ControlStatus::kNonFiniteValue;
  output.desired_position = ik_.state().position;
  output.height_offset = depth_;
  output.command.mode = CommandMode::kPosition;
  output.command.values = ik_.state().position;
  return ik_.state().unreachable ? ControlStatus::kUnreachable : ControlStatus::kOk;
}

}  // namespace baxter
