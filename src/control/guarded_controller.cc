#include "control/guarded_controller.h"

#include <algorithm>
#include <cmath>

namespace baxter {

namespace {

// The share of the way a first-order filter of time constant tau moves in
// one period (all the way without a filter).
double filterShare(double period, double tau) { return tau > 0 ? 1.0 - std::exp(-period / tau) : 1.0; }

}  // namespace

bool isFinite(const RobotState& state) {
  const ArmJointState& arm = state.right;
  return std::isfinite(state.time) && arm.position.allFinite() && arm.velocity.allFinite() &&
         arm.effort.allFinite() && state.endpoint.wrench.allFinite() && state.endpoint.twist.allFinite() &&
         state.endpoint.pose.matrix().allFinite();
}

PenForceEstimate::PenForceEstimate(const ArmChain& pen_chain, const ForceEstimateConfig& config)
    : chain_(pen_chain), config_(config) {
  for (int i = 0; i < kArmJoints; ++i) joint_damping_[i] = chain_.joint(i).damping;
}

Eigen::Vector3d PenForceEstimate::staticForce(const RobotState& state, const ArmTerms& terms, double dt) {
  const Eigen::Vector3d reported = state.endpoint.wrench.head<3>();
  if (!config_.compensate_arm_dynamics) return reported;
  const JointVector& dq = state.right.velocity;
  if (dt > 0) {
    acceleration_ +=
        filterShare(dt, config_.filter_time_constant) * ((dq - previous_velocity_) / dt - acceleration_);
  }
  previous_velocity_ = dq;
  previous_time_ = state.time;
  // The torques the arm spends on its own motion, read by a static estimate
  // as if the pen were pushed: through the same least-squares map. The
  // filtered acceleration is the estimate's own, so H ddq + C dq is one more
  // Newton-Euler pass, on the tick's joint poses.
  const JointVector own =
      chain_.inverseDynamics(terms.joint_poses, dq, acceleration_, false) + joint_damping_.cwiseProduct(dq);
  const ArmJacobian& jacobian = terms.jacobian;
  const Eigen::Matrix<double, 6, 6> jjt =
      jacobian * jacobian.transpose() + 1e-4 * Eigen::Matrix<double, 6, 6>::Identity();
  const Eigen::Matrix<double, 6, 1> correction = jjt.ldlt().solve(jacobian * own);
  return reported + correction.head<3>();
}

void PenForceEstimate::reset(const RobotState& state) {
  ArmTerms terms;
  computeAllTerms(chain_, state.right.position, state.right.velocity, terms);
  reset(state, terms);
}

void PenForceEstimate::update(const RobotState& state, const Eigen::Isometry3d& rMo, bool pen_up,
                              double period) {
  ArmTerms terms;
  computeAllTerms(chain_, state.right.position, state.right.velocity, terms);
  update(state, terms, rMo, pen_up, period);
}

void PenForceEstimate::reset(const RobotState& state, const ArmTerms& terms) {
  previous_velocity_ = state.right.velocity;
  previous_time_ = state.time;
  acceleration_.setZero();
  filtered_ = staticForce(state, terms, 0.0);
  bias_ = config_.tare_while_pen_up ? filtered_ : Eigen::Vector3d::Zero();
  force_in_sheet_.setZero();
}

void PenForceEstimate::update(const RobotState& state, const ArmTerms& terms, const Eigen::Isometry3d& rMo,
                              bool pen_up, double period) {
  // Measurements, not ticks: over ROS a tick may read the same joint state
  // twice, or come after two. Whole ticks, so that a simulation, where every
  // tick has its own state, computes exactly with the period.
  const double ticks = std::round((state.time - previous_time_) / period);
  measurement_step_ = ticks >= 1 ? ticks * period : 0.0;
  if (measurement_step_ <= 0) return;
  const double dt = measurement_step_;
  filtered_ += filterShare(dt, config_.filter_time_constant) * (staticForce(state, terms, dt) - filtered_);
  const bool still = state.endpoint.twist.head<3>().norm() < config_.tare_speed_max;
  if (config_.tare_while_pen_up && pen_up && still && (filtered_ - bias_).norm() < config_.tare_gate) {
    bias_ += filterShare(dt, config_.tare_time_constant) * (filtered_ - bias_);
  }
  // Eq. 25: rotation only.
  force_in_sheet_ = rMo.linear().transpose() * (filtered_ - bias_);
}

GuardedController::GuardedController(const ArmChain& pen_chain, const ControllerConfig& config)
    : chain_(pen_chain), config_(config), force_(chain_, config.force) {
  lower_ = chain_.lowerLimits();
  upper_ = chain_.upperLimits();
  const JointVector urdf_speed = chain_.velocityLimits();
  for (int i = 0; i < kArmJoints; ++i)
    speed_limit_[i] = std::min(config_.safety.max_joint_speed[i], urdf_speed[i]);
  torque_limit_ = chain_.effortLimits();
}

void GuardedController::setTorqueLimit(const JointVector& limit) {
  torque_limit_ = limit.cwiseAbs().cwiseMin(chain_.effortLimits());
}

void GuardedController::reset(const RobotState& state) {
  if (state.right.position.allFinite()) {
    hold_ = state.right.position;
    has_hold_ = true;
  }
  computeAllTerms(chain_, state.right.position, state.right.velocity, terms_);
  force_.reset(state, terms_);
  resetLaw(state);
}

void GuardedController::clampCommand(const ControlInput& input, ControlOutput& output) const {
  JointVector& values = output.command.values;
  const JointVector& q = input.state.right.position;
  const double margin = config_.ik.joint_limit_margin;
  switch (output.command.mode) {
    case CommandMode::kPosition:
    case CommandMode::kRawPosition:
      values =
          values.cwiseMax((lower_.array() + margin).matrix()).cwiseMin((upper_.array() - margin).matrix());
      break;
    case CommandMode::kVelocity:
      values = values.cwiseMax(-speed_limit_).cwiseMin(speed_limit_);
      break;
    case CommandMode::kTorque: {
      const JointVector& dq = input.state.right.velocity;
      const SafetyConfig& safety = config_.safety;
      for (int i = 0; i < kArmJoints; ++i) {
        // A wall inside the margin: the IK never asks for it, so only an
        // overshoot or a push reaches it.
        const double into_lower = lower_[i] + margin - q[i], into_upper = q[i] - (upper_[i] - margin);
        if (into_lower > 0) values[i] += safety.joint_limit_wall_stiffness * into_lower;
        if (into_upper > 0) values[i] -= safety.joint_limit_wall_stiffness * into_upper;
        const double overspeed = std::abs(dq[i]) - speed_limit_[i];
        if (overspeed > 0) values[i] -= std::copysign(safety.overspeed_braking * overspeed, dq[i]);
      }
      values = values.cwiseMax(-torque_limit_).cwiseMin(torque_limit_);
      output.commanded_torque = values;
      break;
    }
  }
}

void GuardedController::update(const ControlInput& input, ControlOutput& output) noexcept {
  output.status = ControlStatus::kOk;
  output.commanded_torque.setZero();
  const RobotState& state = input.state;
  const PenTarget& target = input.target;
  const bool finite_input = isFinite(state) && target.position.allFinite() && target.velocity.allFinite() &&
                            target.axis.allFinite() && input.rMo.matrix().allFinite() &&
                            std::isfinite(input.period) && input.period > 0;
  if (!finite_input) {
    output.status = ControlStatus::kNonFiniteValue;
  } else {
    hold_ = state.right.position;
    has_hold_ = true;
    // The arm's terms once for the tick, for the estimate and the law.
    computeAllTerms(chain_, state.right.position, state.right.velocity, terms_);
    force_.update(state, terms_, input.rMo, !target.drawing, input.period);
    output.force_in_sheet = force_.forceInSheet();
    output.normal_force = force_.pressingForce();
    const double stop = config_.safety.joint_limit_stop_margin;
    const JointVector& q = state.right.position;
    if (((q - lower_).array() < stop).any() || ((upper_ - q).array() < stop).any()) {
      output.status = ControlStatus::kJointLimit;
    } else if (output.normal_force > config_.safety.pen_force_limit) {
      output.status = ControlStatus::kPenForceLimit;
    } else {
      output.status = computeLaw(input, terms_, force_, output);
      if (output.status == ControlStatus::kOk) {
        clampCommand(input, output);
        if (!output.command.values.allFinite()) output.status = ControlStatus::kNonFiniteValue;
      }
    }
  }
  if (output.status != ControlStatus::kOk) {
    // A safe stop holds where the arm is (lifting the pen is the
    // session's); before any finite position, a zero velocity stops it.
    output.command.mode = has_hold_ ? CommandMode::kPosition : CommandMode::kVelocity;
    output.command.values = has_hold_ ? hold_ : JointVector::Zero();
    output.commanded_torque.setZero();
  }
}

}  // namespace baxter
