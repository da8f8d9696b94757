#include "vision/pose_solver.h"

#include <Eigen/Dense>
#include <cmath>

namespace baxter {

namespace {

// Position error and orientation error (rotation vector), base frame.
Eigen::Matrix<double, 6, 1> poseError(const Eigen::Isometry3d& current, const PoseTarget& target) {
  Eigen::Matrix<double, 6, 1> error;
  error.head<3>() = target.pose.translation() - current.translation();
  if (target.free_rotation_about_z) {
    const Eigen::Vector3d z_now = current.linear().col(2);
    const Eigen::Vector3d z_want = target.pose.linear().col(2);
    const Eigen::Vector3d axis = z_now.cross(z_want);
    const double angle = std::atan2(axis.norm(), z_now.dot(z_want));
    error.tail<3>() =
        axis.norm() > 1e-12 ? Eigen::Vector3d(axis.normalized() * angle) : Eigen::Vector3d::Zero();
  } else {
    const Eigen::AngleAxisd difference(target.pose.linear() * current.linear().transpose());
    error.tail<3>() = difference.axis() * difference.angle();
  }
  return error;
}

}  // namespace

PoseSolution solvePose(const ArmChain& chain, const PoseTarget& target, const JointVector& q_seed) {
  const JointVector lower = chain.lowerLimits().array() + target.joint_limit_margin;
  const JointVector upper = chain.upperLimits().array() - target.joint_limit_margin;
  PoseSolution solution;
  solution.q = q_seed.cwiseMax(lower).cwiseMin(upper);
  double damping = 1e-3;
  for (int iteration = 0; iteration < target.max_iterations; ++iteration) {
    const Eigen::Isometry3d current = chain.tipPose(solution.q);
    const Eigen::Matrix<double, 6, 1> error = poseError(current, target);
    solution.position_error = error.head<3>().norm();
    solution.orientation_error = error.tail<3>().norm();
    solution.iterations = iteration;
    if (solution.position_error < target.position_tolerance &&
        solution.orientation_error < target.orientation_tolerance) {
      solution.converged = true;
      return solution;
    }
    ArmJacobian jacobian = chain.jacobian(solution.q);
    if (target.free_rotation_about_z) {
      // Remove the angular component about the tip axis from the task.
      const Eigen::Vector3d z = current.linear().col(2);
      const Eigen::Matrix3d project = Eigen::Matrix3d::Identity() - z * z.transpose();
      jacobian.bottomRows<3>() = project * jacobian.bottomRows<3>();
    }
    const Eigen::Matrix<double, 6, 6> jjt =
        jacobian * jacobian.transpose() + damping * Eigen::Matrix<double, 6, 6>::Identity();
    JointVector step = jacobian.transpose() * jjt.ldlt().solve(error);
    const double largest = step.cwiseAbs().maxCoeff();
    if (largest > 0.2) step *= 0.2 / largest;
    solution.q = (solution.q + step).cwiseMax(lower).cwiseMin(upper);
  }
  const Eigen::Matrix<double, 6, 1> error = poseError(chain.tipPose(solution.q), target);
  solution.position_error = error.head<3>().norm();
  solution.orientation_error = error.tail<3>().norm();
  solution.converged = solution.position_error < target.position_tolerance &&
                       solution.orientation_error < target.orientation_tolerance;
  return solution;
}

}  // namespace baxter
