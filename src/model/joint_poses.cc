#include "model/joint_poses.h"

#include <yaml-cpp/yaml.h>
#include <cmath>
#include <stdexcept>

#include "io/yaml_text.h"

namespace baxter {

namespace {

JointVector readArm(const YAML::Node& node, const std::string& where) {
  if (!node || !node.IsSequence() || node.size() != kArmJoints) {
    throw std::runtime_error(where + ": expected a list of 7 joint angles (rad)");
  }
  JointVector q;
  for (int i = 0; i < kArmJoints; ++i) {
    try {
      q[i] = node[i].as<double>();
    } catch (const YAML::Exception&) {
      throw std::runtime_error(where + "[" + std::to_string(i) + "]: '" + node[i].Scalar() +
                               "' is not a number");
    }
    if (!std::isfinite(q[i])) {
      throw std::runtime_error(where + "[" + std::to_string(i) + "]: '" + node[i].Scalar() +
                               "' is not a finite number");
    }
  }
  return q;
}

}  // namespace

JointPoses JointPoses::load(const std::string& path) {
  const YAML::Node root = loadYamlFile(path, "joint poses");
  if (!root.IsMap()) throw std::runtime_error(path + ": expected a map of pose names");
  JointPoses poses;
  poses.path_ = path;
  for (const auto& entry : root) {
    const std::string name = entry.first.as<std::string>();
    const YAML::Node& pose = entry.second;
    const std::string where = path + ":" + std::to_string(entry.first.Mark().line + 1) + ": " + name;
    if (!pose.IsMap()) throw std::runtime_error(where + ": expected 'left' and 'right'");
    for (const auto& field : pose) {
      const std::string key = field.first.as<std::string>();
      if (key != "left" && key != "right") {
        throw std::runtime_error(where + ": unknown field '" + key + "' (expected left, right)");
      }
    }
    BothArms arms;
    arms.left = readArm(pose["left"], where + ".left");
    arms.right = readArm(pose["right"], where + ".right");
    poses.poses_[name] = arms;
    poses.names_.push_back(name);
  }
  return poses;
}

const BothArms& JointPoses::get(const std::string& name) const {
  auto it = poses_.find(name);
  if (it == poses_.end()) throw std::runtime_error(path_ + ": no pose named '" + name + "'");
  return it->second;
}

std::vector<std::string> armJointNames(const std::string& side) {
  std::vector<std::string> names;
  for (const char* joint : {"s0", "s1", "e0", "e1", "w0", "w1", "w2"}) names.push_back(side + "_" + joint);
  return names;
}

}  // namespace baxter
