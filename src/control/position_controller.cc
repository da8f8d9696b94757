#include "control/position_controller.h"

namespace baxter {

PositionController::PositionController(const ArmChain& pen_chain, const ControllerConfig& config)
    : GuardedController(pen_chain, config), ik_(pen_chain, config.ik) {}

void PositionController::start(RobotBackend& robot, const RobotState& state) {
  robot.setPositionSpeedRatio(ArmSide::kRight, config().position.speed_ratio);
  reset(state);
}

void PositionController::resetLaw(const RobotState& state) { ik_.reset(state.right.position); }

ControlStatus PositionController::computeLaw(const ControlInput& input, const ArmTerms&,
                                             const PenForceEstimate&, ControlOutput& output) noexcept {
  if (!ik_.step(input.target, input.period)) return ControlStatus::kNonFiniteValue;
  output.desired_position = ik_.state().position;
  output.height_offset = 0.0;
  output.command.mode = CommandMode::kPosition;
  output.command.values = ik_.state().position;
  return ik_.state().unreachable ? ControlStatus::kUnreachable : ControlStatus::kOk;
}

}  // namespace baxter
