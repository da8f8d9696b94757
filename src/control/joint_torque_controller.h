// The thesis's joint-space torque controller (METHOD.md §5, eq. 27):
// tau = Kp (q_d - q) - Kv dq + J^T(q) F + G(q), q_d from the IK, dq the
// finite difference of the measured positions, F a push into the paper.
// Baxter adds its own gravity compensation in torque mode, from its own
// model of the arm: the G(q) of eq. 27 is that compensation, so this
// controller adds none (or its own G(q) when the session suppresses the
// robot's, JointTorqueConfig::robot_compensates_gravity = false).
#pragma once

#include "control/guarded_controller.h"
#include "control/inverse_kinematics.h"

namespace baxter {

// Diagonal joint stiffness and damping around the IK's positions, in
// torque mode, with a constant push into the paper while drawing.
class JointTorqueController : public GuardedController {
 public:
  // The controller over the chain from the robot base to the pen tip.
  JointTorqueController(const ArmChain& pen_chain, const ControllerConfig& config);
  // "torque", as scenarios write it.
  std::string name() const override { return "torque"; }
  // The IK that gives the desired joint positions.
  const InverseKinematics& inverseKinematics() const { return ik_; }

 protected:
  void resetLaw(const RobotState& state) override;
  ControlStatus computeLaw(const ControlInput& input, const ArmTerms& terms, const PenForceEstimate& force,
                           ControlOutput& output) noexcept override;

 private:
  InverseKinematics ik_;
  JointVector stiffness_, damping_;
  JointVector previous_position_ = JointVector::Zero();
  JointVector velocity_ = JointVector::Zero();  // rad/s, filtered
  double push_ = 0.0;                           // N, the push ramped towards pen_push_force
};

}  // namespace baxter
