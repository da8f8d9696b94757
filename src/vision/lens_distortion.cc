#include "vision/lens_distortion.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace baxter {
namespace {

cv::Matx33d cameraMatrix(const CameraIntrinsics& k) { return {k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1}; }

bool same(const CameraIntrinsics& a, const CameraIntrinsics& b) {
  return a.width == b.width && a.height == b.height && a.fx == b.fx && a.fy == b.fy && a.cx == b.cx &&
         a.cy == b.cy;
}

}  // namespace

cv::Point2d distortedPixel(const cv::Point2d& pinhole, const CameraIntrinsics& k, const LensCoefficients& d) {
  const double x = (pinhole.x - k.cx) / k.fx, y = (pinhole.y - k.cy) / k.fy;
  const double r2 = x * x + y * y;
  const double radial = 1 + d[0] * r2 + d[1] * r2 * r2 + d[4] * r2 * r2 * r2;
  const double xd = x * radial + 2 * d[2] * x * y + d[3] * (r2 + 2 * x * x);
  const double yd = y * radial + d[2] * (r2 + 2 * y * y) + 2 * d[3] * x * y;
  return {k.fx * xd + k.cx, k.fy * yd + k.cy};
}

void LensRemap::apply(const cv::Mat& picture, cv::Mat& out, const CameraIntrinsics& k,
                      const LensCoefficients& d) {
  if (!hasDistortion(d)) {
    out = picture;
    return;
  }
  if (!made_ || !same(k, k_) || d != d_) {
    const cv::Matx33d camera = cameraMatrix(k);
    const std::vector<double> coefficients(d.begin(), d.end());
    if (direction_ == Direction::kOutOfLens) {
      // For each pinhole pixel, where the lens put it: cv::undistort's maps.
      cv::initUndistortRectifyMap(camera, coefficients, cv::noArray(), camera, cv::Size(k.width, k.height),
                                  CV_32FC1, map_x_, map_y_);
    } else {
      // For each pixel of the lens's picture, the pinhole pixel of its ray:
      // the lens's model inverted, iterated to a thousandth of a pixel.
      std::vector<cv::Point2f> seen;
      seen.reserve(static_cast<size_t>(k.width) * static_cast<size_t>(k.height));
      for (int v = 0; v < k.height; ++v)
        for (int u = 0; u < k.width; ++u) seen.emplace_back(static_cast<float>(u), static_cast<float>(v));
      std::vector<cv::Point2f> pinhole;
      cv::undistortPoints(seen, pinhole, camera, coefficients, cv::noArray(), camera,
                          cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 40, 1e-6));
      map_x_.create(k.height, k.width, CV_32FC1);
      map_y_.create(k.height, k.width, CV_32FC1);
      for (int v = 0, i = 0; v < k.height; ++v) {
        float* mx = map_x_.ptr<float>(v);
        float* my = map_y_.ptr<float>(v);
        for (int u = 0; u < k.width; ++u, ++i) {
          mx[u] = pinhole[static_cast<size_t>(i)].x;
          my[u] = pinhole[static_cast<size_t>(i)].y;
        }
      }
    }
    k_ = k;
    d_ = d;
    made_ = true;
  }
  // Outside the source: the border's pixels (a wide lens shows no black).
  cv::remap(picture, out, map_x_, map_y_, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
}

}  // namespace baxter
