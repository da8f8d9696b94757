// Shared helpers of the test suite.
#pragma once

#include <opencv2/imgproc.hpp>
#include <random>
#include <vector>

#include "model/arm_chain.h"

namespace baxter::test {

// Centroids of dark, compact blobs (a dot's, of min_area to max_area px) in
// a camera picture.
inline std::vector<Eigen::Vector2d> darkBlobs(const cv::Mat& bgr, int min_area, int max_area) {
  cv::Mat grey, dark, labels, stats, centroids;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  cv::threshold(grey, dark, 80, 255, cv::THRESH_BINARY_INV);
  const int count = cv::connectedComponentsWithStats(dark, labels, stats, centroids);
  std::vector<Eigen::Vector2d> blobs;
  for (int i = 1; i < count; ++i) {
    const int area = stats.at<int>(i, cv::CC_STAT_AREA);
    const int w = stats.at<int>(i, cv::CC_STAT_WIDTH), h = stats.at<int>(i, cv::CC_STAT_HEIGHT);
    const double fill = static_cast<double>(area) / (w * h);
    if (area >= min_area && area <= max_area && fill > 0.6) {
      blobs.emplace_back(centroids.at<double>(i, 0), centroids.at<double>(i, 1));
    }
  }
  return blobs;
}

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
