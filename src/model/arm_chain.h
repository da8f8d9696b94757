// Forward kinematics, Jacobians and rigid-body dynamics of one seven-joint
// Baxter arm, with fixed-size Eigen types so that nothing allocates in a
// control tick.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>

namespace baxter {

constexpr int kArmJoints = 7;
using JointVector = Eigen::Matrix<double, kArmJoints, 1>;
using JointMatrix = Eigen::Matrix<double, kArmJoints, kArmJoints>;
// Rows 0-2 linear velocity of the tip point, rows 3-5 angular velocity, both
// in the chain's base frame (MuJoCo's jacp over jacr).
using ArmJacobian = Eigen::Matrix<double, 6, kArmJoints>;
// baseMjoint_i for every joint of the chain (the frame after its rotation):
// the forward kinematics every other quantity of the chain is computed from.
using ChainPoses = std::array<Eigen::Isometry3d, kArmJoints>;

// One revolute joint of the chain and the rigid body it moves.
struct ChainJoint {
  std::string name;
  // Pose of this joint's frame (at zero angle) in the previous joint's frame,
  // or in the chain base for the first joint.
  Eigen::Isometry3d parent_to_joint = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // in the joint frame
  double lower_limit = 0.0;
  double upper_limit = 0.0;
  double velocity_limit = 0.0;
  double effort_limit = 0.0;
  double damping = 0.0;
  // Everything rigidly attached to this joint's child link, in joint axes.
  double mass = 0.0;
  Eigen::Vector3d center_of_mass = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_about_com = Eigen::Matrix3d::Zero();
};

// A seven-joint serial chain from a fixed base link to a tip frame.
class ArmChain {
 public:
  ArmChain() = default;
  ArmChain(std::string base_link, std::string tip_link, std::array<ChainJoint, kArmJoints> joints,
           const Eigen::Isometry3d& last_joint_to_tip);

  const std::string& baseLink() const { return base_link_; }
  const std::string& tipLink() const { return tip_link_; }
  const ChainJoint& joint(int i) const { return joints_[i]; }
  const Eigen::Isometry3d& lastJointToTip() const { return last_joint_to_tip_; }

  // The same chain ending at another frame rigidly attached to the last body.
  ArmChain withTip(const std::string& tip_name, const Eigen::Isometry3d& last_joint_to_tip) const;

  // The same chain with each moving body's mass and inertia scaled (a
  // deliberately wrong model, like a robot's own).
  ArmChain withMassScale(const std::array<double, kArmJoints>& scale) const;

  JointVector lowerLimits() const;
  JointVector upperLimits() const;
  JointVector velocityLimits() const;
  JointVector effortLimits() const;

  // Gravity in the base frame, m/s^2 (default 9.81 down the base z axis).
  void setGravity(const Eigen::Vector3d& gravity) { gravity_ = gravity; }
  const Eigen::Vector3d& gravity() const { return gravity_; }

  // baseMtip: the tip frame in the base frame.
  Eigen::Isometry3d tipPose(const JointVector& q) const;
  // baseMjoint_i for every joint (the frame after its rotation).
  void jointPoses(const JointVector& q, ChainPoses& poses) const;
  // Geometric Jacobian of the tip origin.
  ArmJacobian jacobian(const JointVector& q) const;

  // Joint torques that hold the arm still against gravity, G(q), N·m.
  JointVector gravityTorques(const JointVector& q) const;
  // Joint-space inertia H(q) by the composite rigid body algorithm, kg·m^2.
  JointMatrix massMatrix(const JointVector& q) const;
  // Coriolis and centrifugal torques C(q, dq) dq, N·m.
  JointVector coriolisTorques(const JointVector& q, const JointVector& dq) const;
  // Recursive Newton-Euler: H ddq + C dq + (with_gravity ? G : 0).
  JointVector inverseDynamics(const JointVector& q, const JointVector& dq, const JointVector& ddq,
                              bool with_gravity = true) const;

  // The same quantities from joint poses computed once (jointPoses), so that
  // a control tick runs the forward kinematics once; each gives exactly what
  // its overload on q gives.
  Eigen::Isometry3d tipPose(const ChainPoses& poses) const;
  ArmJacobian jacobian(const ChainPoses& poses) const;
  JointMatrix massMatrix(const ChainPoses& poses) const;
  JointVector inverseDynamics(const ChainPoses& poses, const JointVector& dq, const JointVector& ddq,
                              bool with_gravity = true) const;

 private:
  std::string base_link_;
  std::string tip_link_;
  std::array<ChainJoint, kArmJoints> joints_;
  Eigen::Isometry3d last_joint_to_tip_ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d gravity_{0.0, 0.0, -9.81};
};

}  // namespace baxter
