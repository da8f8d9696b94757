// A static inverse-kinematics solver for whole poses (named poses, reach
// checks): damped least squares on the tip pose, inside the joint limits.
#pragma once

#include <Eigen/Geometry>

#include "model/arm_chain.h"

namespace baxter {

// What the solver must reach.
struct PoseTarget {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // wanted baseMtip
  // When true, rotation about the tip's z axis is free (a pen is symmetric
  // about its axis): only the tip z axis direction is constrained.
  bool free_rotation_about_z = false;
  double position_tolerance = 1e-5;     // m
  double orientation_tolerance = 1e-4;  // rad
  double joint_limit_margin = 0.05;     // rad kept from every joint limit
  int max_iterations = 500;
};

// The outcome of one solve.
struct PoseSolution {
  JointVector q = JointVector::Zero();
  bool converged = false;
  double position_error = 0.0;     // m
  double orientation_error = 0.0;  // rad
  int iterations = 0;
};

// Solves from q_seed; never throws.
PoseSolution solvePose(const ArmChain& chain, const PoseTarget& target, const JointVector& q_seed);

}  // namespace baxter
