// The thesis's differential inverse kinematics for drawing (METHOD.md eq.
// 22-24): the pen tip position as the main task with its feed-forward
// velocity, the pen axis perpendicular to the sheet in the null space of the
// position, rotation about the pen axis free; then joint-limit avoidance in
// the null space of both, adaptive damping near singularities, the velocity
// clamp and the integration of the desired joint positions.
#pragma once

#include <Eigen/Geometry>

#include "control/controller_config.h"
#include "model/arm_chain.h"
#include "planning/pen_trajectory.h"

namespace baxter {

// The IK's integrated state and what it measured on its last step.
struct InverseKinematicsState {
  JointVector position = JointVector::Zero();              // q_des after the step, rad
  JointVector velocity = JointVector::Zero();              // dq of the step, rad/s
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // FK(q_des) before the step
  double position_error = 0.0;                             // m, target minus FK(q_des) before the step
  double axis_error = 0.0;                                 // rad, between the pen axis and the target axis
  double smallest_singular_value = 0.0;                    // of the position Jacobian, m/rad
  bool speed_clamped = false;                              // the joint velocity clamp was active
  bool limit_clamped = false;                              // a joint was held at its limit margin
  bool unreachable = false;                                // the error has stayed large for too long
};

// Differential IK over one chain ending at the pen tip; no allocation after
// construction.
class InverseKinematics {
 public:
  // The IK of the chain from the robot base to the pen tip.
  InverseKinematics(const ArmChain& pen_chain, const InverseKinematicsConfig& config);

  // Starts from the given joint positions (normally the measured ones).
  void reset(const JointVector& q);
  // One step towards target over period seconds; returns false (and keeps
  // the previous joint positions) if anything turned non-finite.
  bool step(const PenTarget& target, double period) noexcept;

  // The integrated joint positions and what the last step measured.
  const InverseKinematicsState& state() const { return state_; }
  // The gains and limits, and the chain, the IK was built with.
  const InverseKinematicsConfig& config() const { return config_; }
  const ArmChain& chain() const { return chain_; }

 private:
  ArmChain chain_;
  InverseKinematicsConfig config_;
  JointVector lower_margin_, upper_margin_;
  InverseKinematicsState state_;
  double time_far_ = 0.0;  // s the error has exceeded unreachable_distance
};

// Damping for a damped pseudo-inverse given the smallest singular value of
// the Jacobian: base damping far from singularities, growing quadratically
// to base + extra as the singular value falls to zero.
double adaptiveDamping(double smallest_singular_value, double base, double extra, double threshold);

// The rotation vector (base frame) that turns the current pen axis onto
// the target axis by the shortest way; zero when they agree.
Eigen::Vector3d axisError(const Eigen::Vector3d& current_axis, const Eigen::Vector3d& target_axis);

}  // namespace baxter
