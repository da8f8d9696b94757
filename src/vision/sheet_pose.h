// The sheet's pose from its four dots: a first estimate by Dementhon and by
// Lagrange (the one with the lower reprojection residual), refined by
// virtual visual servoing warm-started from the previous pose (ViSP vpPose).
#pragma once

#include <Eigen/Geometry>
#include <array>

#include "model/pinhole_camera.h"
#include "model/scene_config.h"

namespace baxter {

// One estimate of cMo, the sheet frame in the camera frame.
struct SheetPoseEstimate {
  bool valid = false;
  Eigen::Isometry3d cMo = Eigen::Isometry3d::Identity();
  double residual_px = 0.0;          // RMS reprojection error of the four dots
  bool from_first_estimate = false;  // true when the linear methods started it
};

// Estimates the sheet pose frame after frame.
class SheetPoseEstimator {
 public:
  // dot_centers: the dots in the sheet frame (SheetConfig::dotCenters()),
  // clockwise from the upper-left, as the tracker orders the pixels.
  explicit SheetPoseEstimator(const std::array<Eigen::Vector3d, 4>& dot_centers,
                              int lost_frames_before_restart = 5);

  // The pose from four dot pixels (clockwise from the upper-left).
  SheetPoseEstimate estimate(const std::array<Eigen::Vector2d, 4>& dot_pixels,
                             const CameraIntrinsics& intrinsics);
  // Tells the estimator a frame had fewer than four dots.
  void dotsLost();
  // Forgets the previous pose.
  void reset();

 private:
  std::array<Eigen::Vector3d, 4> dot_centers_;
  int lost_frames_before_restart_;
  int lost_frames_ = 0;
  bool have_previous_ = false;
  Eigen::Isometry3d previous_ = Eigen::Isometry3d::Identity();
};

// RMS distance in pixels between the dots and the projection of their sheet
// positions through cMo.
double reprojectionResidual(const Eigen::Isometry3d& cMo, const std::array<Eigen::Vector3d, 4>& dot_centers,
                            const std::array<Eigen::Vector2d, 4>& dot_pixels,
                            const CameraIntrinsics& intrinsics);

}  // namespace baxter
