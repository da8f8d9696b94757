#include "control/inverse_kinematics.h"

#include <Eigen/Dense>
#include <cmath>

namespace baxter {

namespace {

using PositionJacobian = Eigen::Matrix<double, 3, kArmJoints>;
using TiltJacobian = Eigen::Matrix<double, 2, kArmJoints>;
using TaskJacobian = Eigen::Matrix<double, 5, kArmJoints>;

// Smallest singular value of a 3x7 Jacobian, from the eigenvalues of J J^T
// (the closed-form 3x3 solver: no iteration, no allocation).
double smallestSingularValue(const PositionJacobian& j) {
  const Eigen::Matrix3d jjt = j * j.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(jjt, Eigen::EigenvaluesOnly);
  return std::sqrt(std::max(solver.eigenvalues()[0], 0.0));
}

}  // namespace

double adaptiveDamping(double smallest_singular_value, double base, double extra, double threshold) {
  if (!(threshold > 0) || smallest_singular_value >= threshold) return base;
  const double closeness = smallest_singular_value / threshold;
  return base + extra * (1.0 - closeness * closeness);
}

Eigen::Vector3d axisError(const Eigen::Vector3d& current_axis, const Eigen::Vector3d& target_axis) {
  const Eigen::Vector3d a = current_axis.normalized(), b = target_axis.normalized();
  const Eigen::Vector3d cross = a.cross(b);
  const double sine = cross.norm();
  const double angle = std::atan2(sine, a.dot(b));
  if (sine < 1e-12) {
    // Aligned, or exactly opposite: then any perpendicular axis will do.
    if (angle < 1.0) return Eigen::Vector3d::Zero();
    const Eigen::Vector3d any = a.unitOrthogonal();
    return any * angle;
  }
  return cross * (angle / sine);
}

InverseKinematics::InverseKinematics(const ArmChain& pen_chain, const InverseKinematicsConfig& config)
    : chain_(pen_chain), config_(config) {
  lower_margin_ = chain_.lowerLimits().array() + config_.joint_limit_margin;
  upper_margin_ = chain_.upperLimits().array() - config_.joint_limit_margin;
  state_.pose = chain_.tipPose(state_.position);
}

void InverseKinematics::reset(const JointVector& q) {
  state_ = InverseKinematicsState{};
  state_.position = q;
  state_.pose = chain_.tipPose(q);
  time_far_ = 0.0;
}

bool InverseKinematics::step(const PenTarget& target, double period) noexcept {
  if (!(period > 0) || !target.position.allFinite() || !target.velocity.allFinite() ||
      !target.axis.allFinite() || target.axis.squaredNorm() < 1e-12) {
    return false;
  }
  const JointVector& q = state_.position;
  const Eigen::Isometry3d pose = chain_.tipPose(q);
  const ArmJacobian jacobian = chain_.jacobian(q);
  const Eigen::Matrix3d rotation = pose.linear();

  // Eq. 22: the position part, and the orientation part as the rotation
  // vector of the shortest turn onto the target axis (the rotation about
  // the axis is free, so this is q_d q_t^-1 for the nearest admissible q_d).
  const Eigen::Vector3d position_error = target.position - pose.translation();
  const Eigen::Vector3d tilt_error_base = axisError(rotation.col(2), target.axis);
  // The pen tip frame's x and y rows: the row about the pen axis is dropped.
  const Eigen::Vector2d tilt_error = (rotation.transpose() * tilt_error_base).head<2>();

  const PositionJacobian j_position = jacobian.topRows<3>();
  const TiltJacobian j_tilt = (rotation.transpose() * jacobian.bottomRows<3>()).topRows<2>();

  const double sigma = smallestSingularValue(j_position);
  const double lambda =
      adaptiveDamping(sigma, config_.damping, config_.singular_damping, config_.singular_value_threshold);
  const Eigen::Matrix<double, kArmJoints, 3> j_position_pinv =
      j_position.transpose() * (j_position * j_position.transpose() + lambda * Eigen::Matrix3d::Identity())
                                   .ldlt()
                                   .solve(Eigen::Matrix3d::Identity());
  const JointMatrix position_null_space = JointMatrix::Identity() - j_position_pinv * j_position;

  // Eq. 23 with the feed-forward velocity of eq. 24.
  JointVector dq = j_position_pinv * (target.velocity + config_.position_gain * position_error);
  // The tilt rows keep the same damping, which bounds them where the wrist
  // lines up.
  const TiltJacobian j_tilt_used =
      config_.exact_orientation_priority ? TiltJacobian(j_tilt * position_null_space) : j_tilt;
  const Eigen::Matrix<double, kArmJoints, 2> j_tilt_pinv =
      j_tilt_used.transpose() * (j_tilt_used * j_tilt_used.transpose() + lambda * Eigen::Matrix2d::Identity())
                                    .ldlt()
                                    .solve(Eigen::Matrix2d::Identity());
  if (config_.exact_orientation_priority) {
    dq += j_tilt_pinv * (config_.orientation_gain * tilt_error - j_tilt * dq);
  } else {
    dq += position_null_space * j_tilt_pinv * (config_.orientation_gain * tilt_error);
  }

  // Joint-limit avoidance in the null space of both tasks: each joint in its
  // zone is pushed away from the near limit, harder the closer it gets.
  JointVector avoid = JointVector::Zero();
  bool avoiding = false;
  if (config_.joint_limit_zone > 0) {
    for (int i = 0; i < kArmJoints; ++i) {
      const double to_lower = q[i] - lower_margin_[i], to_upper = upper_margin_[i] - q[i];
      const double depth_lower = 1.0 - to_lower / config_.joint_limit_zone;
      const double depth_upper = 1.0 - to_upper / config_.joint_limit_zone;
      if (depth_lower > 0) avoid[i] += config_.joint_limit_speed * std::min(depth_lower, 1.0) * depth_lower;
      if (depth_upper > 0) avoid[i] -= config_.joint_limit_speed * std::min(depth_upper, 1.0) * depth_upper;
      avoiding = avoiding || depth_lower > 0 || depth_upper > 0;
    }
  }
  if (avoiding) {
    TaskJacobian j_task;
    j_task << j_position, j_tilt;
    const Eigen::Matrix<double, 5, 5> jjt =
        j_task * j_task.transpose() + lambda * Eigen::Matrix<double, 5, 5>::Identity();
    const JointVector projected = avoid - j_task.transpose() * jjt.ldlt().solve(j_task * avoid);
    dq += projected;
  }

  // The clamp scales the whole vector, so that the pen keeps its direction.
  const double largest = dq.cwiseAbs().maxCoeff();
  const double speed_limit = config_.max_joint_speed;
  state_.speed_clamped = largest > speed_limit;
  if (state_.speed_clamped) dq *= speed_limit / largest;

  // Eq. 20, inside the limits minus the margin; a joint that starts outside
  // the margin may only move back in.
  JointVector next = q + dq * period;
  state_.limit_clamped = false;
  for (int i = 0; i < kArmJoints; ++i) {
    const double low = std::min(lower_margin_[i], q[i]), high = std::max(upper_margin_[i], q[i]);
    if (next[i] < low || next[i] > high) {
      next[i] = std::min(std::max(next[i], low), high);
      state_.limit_clamped = true;
    }
  }
  if (!next.allFinite() || !std::isfinite(sigma)) return false;

  state_.velocity = (next - q) / period;
  state_.position = next;
  state_.pose = pose;
  state_.position_error = position_error.norm();
  state_.axis_error = tilt_error_base.norm();
  state_.smallest_singular_value = sigma;
  time_far_ = state_.position_error > config_.unreachable_distance ? time_far_ + period : 0.0;
  state_.unreachable = time_far_ > config_.unreachable_time;
  return true;
}

}  // namespace baxter
