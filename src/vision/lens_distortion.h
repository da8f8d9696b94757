// A camera lens's distortion (Baxter's camera_info convention: plumb_bob,
// k1, k2, p1, p2, k3 on the normalised image coordinates) and the two
// resamplings between a pinhole picture and the lens's: the twin draws its
// pinhole render through the lens; a backend whose camera reports its lens
// takes the distortion out before the core, whose camera model is a
// pinhole, sees the picture.
#pragma once

#include <array>
#include <opencv2/core.hpp>

#include "model/pinhole_camera.h"

namespace baxter {

using LensCoefficients = std::array<double, 5>;  // k1, k2, p1, p2, k3

inline bool hasDistortion(const LensCoefficients& d) {
  for (double c : d)
    if (c != 0.0) return true;
  return false;
}

// Where the lens shows a pinhole pixel (intrinsics k): the pixel of the
// same ray in the distorted picture.
cv::Point2d distortedPixel(const cv::Point2d& pinhole, const CameraIntrinsics& k, const LensCoefficients& d);

// One direction of resampling, its maps kept for the last window, lens and
// intrinsics (made again when any of them changes). Not thread-safe: one
// per thread that draws.
class LensRemap {
 public:
  enum class Direction {
    kThroughLens,  // a pinhole picture as the lens shows it
    kOutOfLens,    // the lens's picture as a pinhole's (cv::undistort's)
  };
  explicit LensRemap(Direction direction) : direction_(direction) {}

  // out = picture resampled; picture's size is k's window. Without any
  // distortion, out shares picture's pixels.
  void apply(const cv::Mat& picture, cv::Mat& out, const CameraIntrinsics& k, const LensCoefficients& d);

 private:
  Direction direction_;
  cv::Mat map_x_, map_y_;
  CameraIntrinsics k_;
  LensCoefficients d_{};
  bool made_ = false;
};

}  // namespace baxter
