#include "control/operational_space_law.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "control/inverse_kinematics.h"

namespace baxter {

void penTask(const Eigen::Matrix3d& sheet, const Eigen::Isometry3d& pose, const ArmJacobian& jacobian,
             const JointVector& dq, const Eigen::Vector3d& reference_position,
             const Eigen::Vector3d& reference_velocity, const Eigen::Vector3d& reference_axis,
             PenTask& task) noexcept {
  const Eigen::Matrix3d rotation = pose.linear();
  PenTaskJacobian& j_task = task.jacobian;
  j_task.topRows<3>() = sheet.transpose() * jacobian.topRows<3>();
  j_task.bottomRows<2>() = (rotation.transpose() * jacobian.bottomRows<3>()).topRows<2>();
  task.error.head<3>() = sheet.transpose() * (reference_position - pose.translation());
  task.error.tail<2>() = (rotation.transpose() * axisError(rotation.col(2), reference_axis)).head<2>();
  const PenTaskVector task_velocity = j_task * dq;
  task.velocity_error.head<3>() = sheet.transpose() * reference_velocity - task_velocity.head<3>();
  task.velocity_error.tail<2>() = -task_velocity.tail<2>();
}

void operationalSpaceTorque(const OperationalSpaceInput& input, const OperationalSpaceGains& gains,
                            OperationalSpaceOutput& output) noexcept {
  const PenTaskJacobian& j_task = input.task.jacobian;
  const PenTaskVector& error = input.task.error;
  const PenTaskVector& velocity_error = input.task.velocity_error;

  // The task-space inertia Lambda = (J H^-1 J^T)^-1 couples the directions
  // (see decouple_directions) and makes the null space dynamically
  // consistent.
  const Eigen::LDLT<JointMatrix> inertia_ldlt(input.mass_matrix);
  const Eigen::Matrix<double, kArmJoints, kPenTaskSize> inverse_inertia_jt =
      inertia_ldlt.solve(j_task.transpose());
  const PenTaskMatrix task_mobility =
      j_task * inverse_inertia_jt + kTaskMobilityRegularisation * PenTaskMatrix::Identity();
  PenTaskMatrix& task_inertia = output.task_inertia;
  task_inertia = task_mobility.ldlt().solve(PenTaskMatrix::Identity());

  // Each direction's damping comes from the inertia of its own sub-task
  // (position alone, tilt alone): the 5-D inertia's tilt diagonal holds the
  // pen tip still and so carries the whole arm, and a damping sized on it
  // overloads the wrist's series springs.
  const Eigen::Matrix3d position_inertia =
      (task_mobility.topLeftCorner<3, 3>()).ldlt().solve(Eigen::Matrix3d::Identity());
  const Eigen::Matrix2d tilt_inertia =
      (task_mobility.bottomRightCorner<2, 2>()).ldlt().solve(Eigen::Matrix2d::Identity());
  PenTaskVector& direction_inertia = output.direction_inertia;
  direction_inertia << position_inertia.diagonal(), tilt_inertia.diagonal();

  const PenTaskVector& stiffness = gains.stiffness;
  const PenTaskVector& damping_ratio = gains.damping_ratio;
  PenTaskVector& wrench = output.wrench;
  for (int i = 0; i < kPenTaskSize; ++i) {
    const double damping =
        2.0 * damping_ratio[i] * std::sqrt(std::max(direction_inertia[i], 0.0) * stiffness[i]);
    wrench[i] = stiffness[i] * error[i] + damping * velocity_error[i];
  }
  if (gains.decouple_directions) {
    // Each direction's force asks for the acceleration it would give alone;
    // the task inertia then adds what the other directions need, so that a
    // move along the paper does not push or pull the pen along the normal.
    PenTaskVector acceleration;
    for (int i = 0; i < kPenTaskSize; ++i) acceleration[i] = wrench[i] / std::max(task_inertia(i, i), 1e-6);
    wrench = task_inertia * acceleration;
  }
  // The feed-forward (the contact force set-point and its feedback).
  wrench += input.feedforward;

  // Dynamically consistent null space: N^T = I - J^T (H^-1 J^T Lambda)^T.
  const Eigen::Matrix<double, kArmJoints, kPenTaskSize> consistent_inverse =
      inverse_inertia_jt * task_inertia;
  const JointMatrix null_space_t =
      JointMatrix::Identity() - j_task.transpose() * consistent_inverse.transpose();
  const JointVector posture = gains.posture_stiffness.cwiseProduct(input.posture_error) -
                              gains.posture_damping.cwiseProduct(input.joint_velocity);

  output.torque = j_task.transpose() * wrench + null_space_t * posture;
}

}  // namespace baxter
