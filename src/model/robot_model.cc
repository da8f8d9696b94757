#include "model/robot_model.h"

#include <urdf_parser/urdf_parser.h>
#include <algorithm>
#include <functional>
#include <stdexcept>

#include "io/text_file.h"

namespace baxter {

namespace {

Eigen::Isometry3d toIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  double x = 0, y = 0, z = 0, w = 1;
  pose.rotation.getQuaternion(x, y, z, w);
  t.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return t;
}

JointType toJointType(int urdf_type) {
  switch (urdf_type) {
    case urdf::Joint::FIXED:
      return JointType::kFixed;
    case urdf::Joint::REVOLUTE:
      return JointType::kRevolute;
    case urdf::Joint::CONTINUOUS:
      return JointType::kContinuous;
    case urdf::Joint::PRISMATIC:
      return JointType::kPrismatic;
    default:
      return JointType::kOther;
  }
}

// Mass properties of two rigidly joined bodies, both already in one frame.
LinkInertial combine(const LinkInertial& a, const LinkInertial& b) {
  LinkInertial sum;
  sum.mass = a.mass + b.mass;
  if (sum.mass <= 0.0) return sum;
  sum.center_of_mass = (a.mass * a.center_of_mass + b.mass * b.center_of_mass) / sum.mass;
  auto shifted = [&](const LinkInertial& part) {
    const Eigen::Vector3d d = part.center_of_mass - sum.center_of_mass;
    return Eigen::Matrix3d(part.inertia +
                           part.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  sum.inertia = shifted(a) + shifted(b);
  return sum;
}

LinkInertial transformed(const LinkInertial& inertial, const Eigen::Isometry3d& frame) {
  LinkInertial out = inertial;
  out.center_of_mass = frame * inertial.center_of_mass;
  out.inertia = frame.linear() * inertial.inertia * frame.linear().transpose();
  return out;
}

}  // namespace

RobotModel RobotModel::fromUrdfFile(const std::string& path) {
  return fromUrdfString(readTextFile(path, "robot description"), path);
}

RobotModel RobotModel::fromUrdfString(const std::string& xml, const std::string& source_name) {
  urdf::ModelInterfaceSharedPtr urdf_model = urdf::parseURDF(xml);
  if (!urdf_model) {
    throw std::runtime_error(source_name + ": not a valid URDF (urdfdom could not parse it)");
  }
  RobotModel model;
  model.source_ = source_name;
  if (!urdf_model->getRoot()) throw std::runtime_error(source_name + ": URDF has no root link");
  model.root_link_ = urdf_model->getRoot()->name;

  for (const auto& [name, joint] : urdf_model->joints_) {
    JointDescription j;
    j.name = name;
    j.type = toJointType(joint->type);
    j.parent_link = joint->parent_link_name;
    j.child_link = joint->child_link_name;
    j.parent_to_joint = toIsometry(joint->parent_to_joint_origin_transform);
    j.axis = Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z);
    if (j.type != JointType::kFixed) {
      if (j.axis.norm() < 1e-12) {
        throw std::runtime_error(source_name + ": joint '" + name + "' has a zero axis");
      }
      j.axis.normalize();
    }
    if (joint->limits) {
      j.lower_limit = joint->limits->lower;
      j.upper_limit = joint->limits->upper;
      j.velocity_limit = joint->limits->velocity;
      j.effort_limit = joint->limits->effort;
    }
    if (joint->dynamics) {
      j.damping = joint->dynamics->damping;
      j.friction = joint->dynamics->friction;
    }
    model.joints_[name] = j;
  }

  // Depth-first order from the root, so that iteration follows the tree.
  std::function<void(const urdf::LinkConstSharedPtr&)> visit = [&](const urdf::LinkConstSharedPtr& link) {
    LinkDescription l;
    l.name = link->name;
    if (link->parent_joint) l.parent_joint = link->parent_joint->name;
    if (link->inertial) {
      LinkInertial in;
      in.mass = link->inertial->mass;
      const Eigen::Isometry3d origin = toIsometry(link->inertial->origin);
      Eigen::Matrix3d inertia;
      const auto& i = *link->inertial;
      inertia << i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz;
      in.center_of_mass = origin.translation();
      in.inertia = origin.linear() * inertia * origin.linear().transpose();
      l.inertial = in;
    }
    for (const auto& child_joint : link->child_joints) l.child_joints.push_back(child_joint->name);
    model.links_[l.name] = l;
    model.link_order_.push_back(l.name);
    if (link->parent_joint) model.joint_order_.push_back(link->parent_joint->name);
    for (const auto& child : link->child_links) visit(child);
  };
  visit(urdf_model->getRoot());
  return model;
}

bool RobotModel::hasLink(const std::string& name) const { return links_.count(name) > 0; }

bool RobotModel::hasJoint(const std::string& name) const { return joints_.count(name) > 0; }

const LinkDescription& RobotModel::link(const std::string& name) const {
  auto it = links_.find(name);
  if (it == links_.end()) throw std::runtime_error(source_ + ": no link named '" + name + "'");
  return it->second;
}

const JointDescription& RobotModel::joint(const std::string& name) const {
  auto it = joints_.find(name);
  if (it == joints_.end()) throw std::runtime_error(source_ + ": no joint named '" + name + "'");
  return it->second;
}

Eigen::Isometry3d RobotModel::linkPose(const std::string& link_name,
                                       const std::map<std::string, double>& joint_positions) const {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  std::string current = link_name;
  while (true) {
    const LinkDescription& l = link(current);
    if (l.parent_joint.empty()) break;
    const JointDescription& j = joint(l.parent_joint);
    Eigen::Isometry3d step = j.parent_to_joint;
    auto it = joint_positions.find(j.name);
    const double value = it == joint_positions.end() ? 0.0 : it->second;
    if (j.type == JointType::kRevolute || j.type == JointType::kContinuous) {
      step.linear() = step.linear() * Eigen::AngleAxisd(value, j.axis).toRotationMatrix();
    } else if (j.type == JointType::kPrismatic) {
      step.translation() += step.linear() * (j.axis * value);
    }
    pose = step * pose;
    current = j.parent_link;
  }
  return pose;
}

LinkInertial RobotModel::rigidBodyInertial(const std::string& link_name) const {
  LinkInertial total;
  std::function<void(const std::string&, const Eigen::Isometry3d&)> visit =
      [&](const std::string& name, const Eigen::Isometry3d& frame) {
        const LinkDescription& l = link(name);
        if (l.inertial) total = combine(total, transformed(*l.inertial, frame));
        for (const std::string& child_joint : l.child_joints) {
          const JointDescription& j = joint(child_joint);
          if (j.type == JointType::kFixed) visit(j.child_link, frame * j.parent_to_joint);
        }
      };
  visit(link_name, Eigen::Isometry3d::Identity());
  return total;
}

RobotModel RobotModel::withFixedJointOrigin(const std::string& joint_name,
                                            const Eigen::Isometry3d& origin) const {
  if (joint(joint_name).type != JointType::kFixed)
    throw std::runtime_error(source_ + ": joint '" + joint_name + "' is not a fixed joint");
  RobotModel moved = *this;
  moved.joints_.at(joint_name).parent_to_joint = origin;
  return moved;
}

ArmChain RobotModel::armChain(const std::string& base_link, const std::string& tip_link) const {
  // Walk up from the tip to the base, collecting joints.
  std::vector<std::string> path;
  std::string current = tip_link;
  link(base_link);
  while (current != base_link) {
    const LinkDescription& l = link(current);
    if (l.parent_joint.empty()) {
      throw std::runtime_error(source_ + ": link '" + tip_link + "' is not below '" + base_link + "'");
    }
    path.push_back(l.parent_joint);
    current = joint(l.parent_joint).parent_link;
  }
  std::reverse(path.begin(), path.end());

  std::vector<std::string> moving;
  for (const std::string& name : path) {
    const JointType type = joint(name).type;
    if (type == JointType::kRevolute || type == JointType::kContinuous) {
      moving.push_back(name);
    } else if (type != JointType::kFixed) {
      throw std::runtime_error(source_ + ": joint '" + name +
                               "' on the arm chain is neither revolute nor fixed");
    }
  }
  if (moving.size() != static_cast<size_t>(kArmJoints)) {
    throw std::runtime_error(source_ + ": the chain from '" + base_link + "' to '" + tip_link + "' has " +
                             std::to_string(moving.size()) + " moving joints, expected 7");
  }

  std::array<ChainJoint, kArmJoints> chain_joints;
  Eigen::Isometry3d accumulated = Eigen::Isometry3d::Identity();
  int index = 0;
  for (const std::string& name : path) {
    const JointDescription& j = joint(name);
    accumulated = accumulated * j.parent_to_joint;
    if (j.type == JointType::kFixed) continue;
    ChainJoint& c = chain_joints[index];
    c.name = j.name;
    c.parent_to_joint = accumulated;
    c.axis = j.axis;
    c.lower_limit = j.lower_limit;
    c.upper_limit = j.upper_limit;
    c.velocity_limit = j.velocity_limit;
    c.effort_limit = j.effort_limit;
    c.damping = j.damping;
    // The body moved by this joint ends at the next movable joint.
    const LinkInertial body = rigidBodyInertial(j.child_link);
    c.mass = body.mass;
    c.center_of_mass = body.center_of_mass;
    c.inertia_about_com = body.inertia;
    accumulated = Eigen::Isometry3d::Identity();
    ++index;
  }
  return ArmChain(base_link, tip_link, chain_joints, accumulated);
}

}  // namespace baxter
