#include "model/arm_chain.h"

#include <utility>

namespace baxter {

namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

}  // namespace

ArmChain::ArmChain(std::string base_link, std::string tip_link, std::array<ChainJoint, kArmJoints> joints,
                   const Eigen::Isometry3d& last_joint_to_tip)
    : base_link_(std::move(base_link)),
      tip_link_(std::move(tip_link)),
      joints_(std::move(joints)),
      last_joint_to_tip_(last_joint_to_tip) {}

ArmChain ArmChain::withTip(const std::string& tip_name, const Eigen::Isometry3d& last_joint_to_tip) const {
  ArmChain copy = *this;
  copy.tip_link_ = tip_name;
  copy.last_joint_to_tip_ = last_joint_to_tip;
  return copy;
}

ArmChain ArmChain::withMassScale(const std::array<double, kArmJoints>& scale) const {
  ArmChain copy = *this;
  for (int i = 0; i < kArmJoints; ++i) {
    copy.joints_[i].mass *= scale[i];
    copy.joints_[i].inertia_about_com *= scale[i];
  }
  return copy;
}

JointVector ArmChain::lowerLimits() const {
  JointVector v;
  for (int i = 0; i < kArmJoints; ++i) v[i] = joints_[i].lower_limit;
  return v;
}

JointVector ArmChain::upperLimits() const {
  JointVector v;
  for (int i = 0; i < kArmJoints; ++i) v[i] = joints_[i].upper_limit;
  return v;
}

JointVector ArmChain::velocityLimits() const {
  JointVector v;
  for (int i = 0; i < kArmJoints; ++i) v[i] = joints_[i].velocity_limit;
  return v;
}

JointVector ArmChain::effortLimits() const {
  JointVector v;
  for (int i = 0; i < kArmJoints; ++i) v[i] = joints_[i].effort_limit;
  return v;
}

void ArmChain::jointPoses(const JointVector& q, ChainPoses& poses) const {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (int i = 0; i < kArmJoints; ++i) {
    pose = pose * joints_[i].parent_to_joint;
    pose.linear() = pose.linear() * Eigen::AngleAxisd(q[i], joints_[i].axis).toRotationMatrix();
    poses[i] = pose;
  }
}

Eigen::Isometry3d ArmChain::tipPose(const JointVector& q) const {
  ChainPoses poses;
  jointPoses(q, poses);
  return tipPose(poses);
}

Eigen::Isometry3d ArmChain::tipPose(const ChainPoses& poses) const {
  return poses[kArmJoints - 1] * last_joint_to_tip_;
}

ArmJacobian ArmChain::jacobian(const JointVector& q) const {
  ChainPoses poses;
  jointPoses(q, poses);
  return jacobian(poses);
}

ArmJacobian ArmChain::jacobian(const ChainPoses& poses) const {
  const Eigen::Vector3d tip = (poses[kArmJoints - 1] * last_joint_to_tip_).translation();
  ArmJacobian jac;
  for (int i = 0; i < kArmJoints; ++i) {
    const Eigen::Vector3d z = poses[i].linear() * joints_[i].axis;
    jac.col(i).head<3>() = z.cross(tip - poses[i].translation());
    jac.col(i).tail<3>() = z;
  }
  return jac;
}

JointVector ArmChain::inverseDynamics(const JointVector& q, const JointVector& dq, const JointVector& ddq,
                                      bool with_gravity) const {
  ChainPoses poses;
  jointPoses(q, poses);
  return inverseDynamics(poses, dq, ddq, with_gravity);
}

JointVector ArmChain::inverseDynamics(const ChainPoses& poses, const JointVector& dq, const JointVector& ddq,
                                      bool with_gravity) const {
  // Forward pass in base coordinates; moments are taken about each joint
  // origin. The base accelerates upwards to stand for gravity.
  std::array<Eigen::Vector3d, kArmJoints> force, moment, origin, com_offset;
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();
  Eigen::Vector3d omega_dot = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel = with_gravity ? Eigen::Vector3d(-gravity_) : Eigen::Vector3d::Zero();
  Eigen::Vector3d previous_origin = Eigen::Vector3d::Zero();
  for (int i = 0; i < kArmJoints; ++i) {
    const ChainJoint& joint = joints_[i];
    const Eigen::Matrix3d& rotation = poses[i].linear();
    origin[i] = poses[i].translation();
    const Eigen::Vector3d lever = origin[i] - previous_origin;
    accel += omega_dot.cross(lever) + omega.cross(omega.cross(lever));
    const Eigen::Vector3d z = rotation * joint.axis;
    omega_dot += z * ddq[i] + omega.cross(z * dq[i]);
    omega += z * dq[i];
    com_offset[i] = rotation * joint.center_of_mass;
    const Eigen::Vector3d com_accel =
        accel + omega_dot.cross(com_offset[i]) + omega.cross(omega.cross(com_offset[i]));
    const Eigen::Matrix3d inertia = rotation * joint.inertia_about_com * rotation.transpose();
    force[i] = joint.mass * com_accel;
    moment[i] = inertia * omega_dot + omega.cross(inertia * omega);
    previous_origin = origin[i];
  }

  JointVector tau;
  Eigen::Vector3d f_child = Eigen::Vector3d::Zero();
  Eigen::Vector3d n_child = Eigen::Vector3d::Zero();
  Eigen::Vector3d child_origin = Eigen::Vector3d::Zero();
  for (int i = kArmJoints - 1; i >= 0; --i) {
    Eigen::Vector3d n = moment[i] + com_offset[i].cross(force[i]) + n_child;
    if (i < kArmJoints - 1) n += (child_origin - origin[i]).cross(f_child);
    const Eigen::Vector3d f = force[i] + f_child;
    tau[i] = (poses[i].linear() * joints_[i].axis).dot(n);
    f_child = f;
    n_child = n;
    child_origin = origin[i];
  }
  return tau;
}

JointVector ArmChain::gravityTorques(const JointVector& q) const {
  return inverseDynamics(q, JointVector::Zero(), JointVector::Zero(), true);
}

JointVector ArmChain::coriolisTorques(const JointVector& q, const JointVector& dq) const {
  return inverseDynamics(q, dq, JointVector::Zero(), false);
}

JointMatrix ArmChain::massMatrix(const JointVector& q) const {
  ChainPoses poses;
  jointPoses(q, poses);
  return massMatrix(poses);
}

JointMatrix ArmChain::massMatrix(const ChainPoses& poses) const {
  // Spatial inertias about the base origin, (angular; linear) ordering,
  // accumulated from the tip inwards into composite bodies.
  using Matrix6 = Eigen::Matrix<double, 6, 6>;
  using Vector6 = Eigen::Matrix<double, 6, 1>;
  std::array<Matrix6, kArmJoints> composite;
  std::array<Vector6, kArmJoints> motion;
  for (int i = 0; i < kArmJoints; ++i) {
    const ChainJoint& joint = joints_[i];
    const Eigen::Matrix3d& rotation = poses[i].linear();
    const Eigen::Vector3d c = poses[i] * joint.center_of_mass;
    const Eigen::Matrix3d cx = skew(c);
    Matrix6 inertia;
    inertia.topLeftCorner<3, 3>() =
        rotation * joint.inertia_about_com * rotation.transpose() + joint.mass * cx * cx.transpose();
    inertia.topRightCorner<3, 3>() = joint.mass * cx;
    inertia.bottomLeftCorner<3, 3>() = joint.mass * cx.transpose();
    inertia.bottomRightCorner<3, 3>() = joint.mass * Eigen::Matrix3d::Identity();
    composite[i] = inertia;
    const Eigen::Vector3d z = rotation * joint.axis;
    motion[i].head<3>() = z;
    motion[i].tail<3>() = poses[i].translation().cross(z);
  }
  for (int i = kArmJoints - 2; i >= 0; --i) composite[i] += composite[i + 1];

  JointMatrix h;
  for (int i = 0; i < kArmJoints; ++i) {
    for (int j = 0; j <= i; ++j) {
      h(i, j) = motion[j].dot(composite[i] * motion[i]);
      h(j, i) = h(i, j);
    }
  }
  return h;
}

}  // namespace baxter
