// Named joint poses of both arms (neutral, untuck, drawing_ready, ...), read
// from models/poses.yaml so that the core, the MJCF keyframes and the tests
// share one table.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "model/arm_chain.h"

namespace baxter {

// Joint positions of both arms, radians, order s0 s1 e0 e1 w0 w1 w2.
struct BothArms {
  JointVector left = JointVector::Zero();
  JointVector right = JointVector::Zero();
};

// The named poses of one poses file.
class JointPoses {
 public:
  // Reads a poses YAML file; throws naming the file, the pose and the field.
  static JointPoses load(const std::string& path);

  bool has(const std::string& name) const { return poses_.count(name) > 0; }
  // Throws naming the file when the pose does not exist.
  const BothArms& get(const std::string& name) const;
  // Pose names in file order.
  const std::vector<std::string>& names() const { return names_; }

 private:
  std::string path_;
  std::map<std::string, BothArms> poses_;
  std::vector<std::string> names_;
};

// The names of the seven joints of one arm, e.g. "right_s0" ... "right_w2".
std::vector<std::string> armJointNames(const std::string& side);

}  // namespace baxter
