// The robot description loaded from a URDF: links, joints, inertials, and the
// seven-joint arm chains built from them.
#pragma once

#include <Eigen/Geometry>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "model/arm_chain.h"

namespace baxter {

// The kinds of URDF joint this project distinguishes.
enum class JointType { kFixed, kRevolute, kContinuous, kPrismatic, kOther };

// One joint as the URDF describes it (SI units, radians).
struct JointDescription {
  std::string name;
  JointType type = JointType::kFixed;
  std::string parent_link;
  std::string child_link;
  Eigen::Isometry3d parent_to_joint = Eigen::Isometry3d::Identity();  // origin
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double lower_limit = 0.0;
  double upper_limit = 0.0;
  double velocity_limit = 0.0;
  double effort_limit = 0.0;
  double damping = 0.0;
  double friction = 0.0;
};

// Mass properties of a link: inertia about the centre of mass, in link axes.
struct LinkInertial {
  double mass = 0.0;
  Eigen::Vector3d center_of_mass = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

// One link as the URDF describes it.
struct LinkDescription {
  std::string name;
  std::string parent_joint;  // empty for the root
  std::vector<std::string> child_joints;
  std::optional<LinkInertial> inertial;
};

// The whole robot tree, loaded with urdfdom; throws std::runtime_error naming
// the source on any parse or consistency error.
class RobotModel {
 public:
  // Loads a URDF file.
  static RobotModel fromUrdfFile(const std::string& path);
  // Loads a URDF document held in memory (the real robot's /robot_description).
  static RobotModel fromUrdfString(const std::string& xml, const std::string& source_name = "URDF string");

  // The name of the root link ("base" for Baxter).
  const std::string& rootLink() const { return root_link_; }
  bool hasLink(const std::string& name) const;
  bool hasJoint(const std::string& name) const;
  const LinkDescription& link(const std::string& name) const;
  const JointDescription& joint(const std::string& name) const;
  // A copy with the origin of a fixed joint moved (a calibrated sensor
  // mount, say); throws when there is no such fixed joint.
  RobotModel withFixedJointOrigin(const std::string& joint_name, const Eigen::Isometry3d& origin) const;
  const std::vector<std::string>& linkNames() const { return link_order_; }
  const std::vector<std::string>& jointNames() const { return joint_order_; }

  // The pose of a link in the root frame with every movable joint at the
  // value given in joint_positions (missing joints at zero).
  Eigen::Isometry3d linkPose(const std::string& link_name,
                             const std::map<std::string, double>& joint_positions = {}) const;

  // The seven-joint chain from base_link to tip_link (any frame below the
  // seventh joint), with each moving body's mass properties merged over the
  // links rigidly attached to it.
  ArmChain armChain(const std::string& base_link, const std::string& tip_link) const;

  // Mass properties of a link and everything fixed to it (through fixed
  // joints, down to the next movable joint), in the link's frame.
  LinkInertial rigidBodyInertial(const std::string& link_name) const;

  // Where the model came from, for error messages.
  const std::string& source() const { return source_; }

 private:
  std::string source_;
  std::string root_link_;
  std::map<std::string, LinkDescription> links_;
  std::map<std::string, JointDescription> joints_;
  std::vector<std::string> link_order_;
  std::vector<std::string> joint_order_;
};

}  // namespace baxter
