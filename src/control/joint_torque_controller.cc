#include "control/joint_torque_controller.h"

#include <algorithm>
#include <cmath>

namespace baxter {

JointTorqueController::JointTorqueController(const ArmChain& pen_chain, const ControllerConfig& config)
    : GuardedController(pen_chain, config), ik_(pen_chain, config.ik) {
  const JointTorqueConfig& c = config.joint_torque;
  for (int i = 0; i < kArmJoints; ++i) {
    stiffness_[i] = c.stiffness[i];
    damping_[i] = c.damping[i];
  }
  setTorqueLimit(JointVector::Constant(c.torque_limit));
}

void JointTorqueController::resetLaw(const RobotState& state) {
  ik_.reset(state.right.position);
  previous_position_ = state.right.position;
  velocity_.setZero();
  push_ = 0.0;
}

ControlStatus JointTorqueController::computeLaw(const ControlInput& input, const ArmTerms& terms,
                                                const PenForceEstimate& force,
                                                ControlOutput& output) noexcept {
  const JointTorqueConfig& c = config().joint_torque;
  const JointVector& q = input.state.right.position;
  if (!ik_.step(input.target, input.period)) return ControlStatus::kNonFiniteValue;
  const JointVector& q_desired = ik_.state().position;
  const double tau = c.velocity_filter_time_constant;
  // Differences between measurements, not ticks (over ROS a tick may read
  // the same joint state again).
  const double dt = force.measurementStep();
  if (dt > 0) {
    const double share = tau > 0 ? 1.0 - std::exp(-dt / tau) : 1.0;
    velocity_ += share * ((q - previous_position_) / dt - velocity_);
    previous_position_ = q;
  }
  const JointVector& dq = velocity_;

  JointVector torque = stiffness_.cwiseProduct(q_desired - q) - c.velocity_period * damping_.cwiseProduct(dq);
  const Eigen::Vector3d normal = input.rMo.linear().col(2);  // into the paper
  double wanted_push = c.pen_push_force;
  if (!input.target.drawing) {
    // Target height above the (estimated) paper, m.
    const double height = -normal.dot(input.target.position - input.rMo.translation());
    wanted_push = c.push_ramp_height > 0 && height < c.push_ramp_height
                      ? c.pen_push_force * std::max(0.0, 1.0 - height / c.push_ramp_height)
                      : 0.0;
  }
  push_ = rampTowards(push_, wanted_push, c.pen_push_force, c.push_ramp_time, input.period);
  if (push_ > 0) {
    Eigen::Matrix<double, 6, 1> push = Eigen::Matrix<double, 6, 1>::Zero();
    push.head<3>() = push_ * normal;
    torque += terms.jacobian.transpose() * push;
  }
  if (!c.robot_compensates_gravity) torque += terms.gravity;

  output.desired_position = q_desired;
  output.height_offset = 0.0;
  output.command.mode = CommandMode::kTorque;
  output.command.values = torque;
  return ik_.state().unreachable ? ControlStatus::kUnreachable : ControlStatus::kOk;
}

}  // namespace baxter
