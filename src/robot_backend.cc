#include "robot_backend.h"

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
