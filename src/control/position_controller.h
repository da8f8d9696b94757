// The position-mode baseline: the IK's joint positions sent in Baxter's
// position mode. start() sets Baxter's speed ratio to
// PositionControllerConfig::speed_ratio through
// RobotBackend::setPositionSpeedRatio. Position mode rather than raw position mode: on
// the robot it keeps Baxter's collision avoidance, and its rate limit feeds
// the joint controllers a velocity, where raw position steps every 2 ms and
// the compliant arm lags behind them.
#pragma once

#include "control/guarded_controller.h"
#include "control/inverse_kinematics.h"

namespace baxter {

// IK positions in position mode; while drawing, the pen's target is
// PositionControllerConfig::press_depth below the estimated sheet.
class PositionController : public GuardedController {
 public:
  // The controller over the chain from the robot base to the pen tip.
  PositionController(const ArmChain& pen_chain, const ControllerConfig& config);
  // "position", as scenarios write it.
  std::string name() const override { return "position"; }
  // Sets the speed ratio of the configuration on the robot, then resets.
  void start(RobotBackend& robot, const RobotState& state) override;
  // The IK that gives the desired joint positions.
  const InverseKinematics& inverseKinematics() const { return ik_; }

 protected:
  void resetLaw(const RobotState& state) override;
  ControlStatus computeLaw(const ControlInput& input, const ArmTerms& terms, const PenForceEstimate& force,
                           ControlOutput& output) noexcept override;

 private:
  InverseKinematics ik_;
  double depth_ = 0.0;  // m, below the planned height, now
};

}  // namespace baxter
