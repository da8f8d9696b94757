#include "backend/robot_backend.h"

namespace baxter {

const char* sideName(ArmSide side) { return side == ArmSide::kLeft ? "left" : "right"; }

const char* modeName(CommandMode mode) {
  switch (mode) {
    case CommandMode::kPosition:
      return "position";
    case CommandMode::kVelocity:
      return "velocity";
    case CommandMode::kTorque:
      return "torque";
    case CommandMode::kRawPosition:
      return "raw_position";
  }
  return "unknown";
}

ArmLimits ArmLimits::of(const ArmChain& chain) {
  ArmLimits limits;
  limits.lower = chain.lowerLimits();
  limits.upper = chain.upperLimits();
  limits.velocity = chain.velocityLimits();
  limits.effort = chain.effortLimits();
  return limits;
}

JointVector limitedCommand(const ArmCommand& command, const ArmLimits& limits) {
  switch (command.mode) {
    case CommandMode::kVelocity:
      return command.values.cwiseMax(-limits.velocity).cwiseMin(limits.velocity);
    case CommandMode::kTorque:
      return command.values.cwiseMax(-limits.effort).cwiseMin(limits.effort);
    case CommandMode::kPosition:
    case CommandMode::kRawPosition:
      break;
  }
  return command.values.cwiseMax(limits.lower).cwiseMin(limits.upper);
}

EndpointState estimateEndpoint(const ArmChain& chain, const ArmJointState& joints,
                               const JointVector& gravity) {
  EndpointState endpoint;
  endpoint.pose = chain.tipPose(joints.position);
  const ArmJacobian jacobian = chain.jacobian(joints.position);
  endpoint.twist = jacobian * joints.velocity;
  const JointVector external = gravity - joints.effort;
  const Eigen::Matrix<double, 6, 6> jjt =
      jacobian * jacobian.transpose() + 1e-4 * Eigen::Matrix<double, 6, 6>::Identity();
  endpoint.wrench = jjt.ldlt().solve(jacobian * external);
  return endpoint;
}

}  // namespace baxter
