// Shared helpers of the test suite.
#pragma once

#include <random>

#include "arm_chain.h"

namespace baxter::test {

// A uniformly random configuration inside the chain's joint limits.
inline JointVector randomConfiguration(const ArmChain& chain, std::mt19937& rng) {
  JointVector q;
  for (int i = 0; i < kArmJoints; ++i) {
    std::uniform_real_distribution<double> uniform(chain.joint(i).lower_limit, chain.joint(i).upper_limit);
    q[i] = uniform(rng);
  }
  return q;
}

// Largest absolute difference of two rotations' matrices.
inline double rotationDifference(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

}  // namespace baxter::test
