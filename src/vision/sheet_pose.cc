#include "vision/sheet_pose.h"

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpPixelMeterConversion.h>
#include <visp3/core/vpPoint.h>
#include <visp3/vision/vpPose.h>
#include <cmath>

#include "vision/visp_eigen.h"

namespace baxter {

double reprojectionResidual(const Eigen::Isometry3d& cMo, const std::array<Eigen::Vector3d, 4>& dot_centers,
                            const std::array<Eigen::Vector2d, 4>& dot_pixels,
                            const CameraIntrinsics& intrinsics) {
  double sum = 0;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d p = cMo * dot_centers[i];
    if (p.z() <= 0) return INFINITY;
    sum += (intrinsics.project(p) - dot_pixels[i]).squaredNorm();
  }
  return std::sqrt(sum / 4);
}

SheetPoseEstimator::SheetPoseEstimator(const std::array<Eigen::Vector3d, 4>& dot_centers,
                                       int lost_frames_before_restart)
    : dot_centers_(dot_centers), lost_frames_before_restart_(lost_frames_before_restart) {}

void SheetPoseEstimator::reset() {
  have_previous_ = false;
  lost_frames_ = 0;
}

void SheetPoseEstimator::dotsLost() {
  if (++lost_frames_ >= lost_frames_before_restart_) have_previous_ = false;
}

SheetPoseEstimate SheetPoseEstimator::estimate(const std::array<Eigen::Vector2d, 4>& dot_pixels,
                                               const CameraIntrinsics& intrinsics) {
  lost_frames_ = 0;
  const vpCameraParameters camera(intrinsics.fx, intrinsics.fy, intrinsics.cx, intrinsics.cy);
  vpPose pose;
  for (int i = 0; i < 4; ++i) {
    vpPoint point(dot_centers_[i].x(), dot_centers_[i].y(), dot_centers_[i].z());
    double x = 0, y = 0;
    vpPixelMeterConversion::convertPoint(camera, dot_pixels[i].x(), dot_pixels[i].y(), x, y);
    point.set_x(x);
    point.set_y(y);
    pose.addPoint(point);
  }
  SheetPoseEstimate result;
  vpHomogeneousMatrix cMo;
  try {
    if (have_previous_) {
      cMo = toVisp(previous_);
    } else {
      // Both linear methods; keep the one that reprojects better (a pose
      // behind the camera reprojects infinitely badly).
      vpHomogeneousMatrix dementhon, lagrange;
      double dementhon_residual = INFINITY, lagrange_residual = INFINITY;
      if (pose.computePose(vpPose::DEMENTHON, dementhon)) {
        dementhon_residual = reprojectionResidual(fromVisp(dementhon), dot_centers_, dot_pixels, intrinsics);
      }
      if (pose.computePose(vpPose::LAGRANGE, lagrange)) {
        lagrange_residual = reprojectionResidual(fromVisp(lagrange), dot_centers_, dot_pixels, intrinsics);
      }
      if (!std::isfinite(dementhon_residual) && !std::isfinite(lagrange_residual)) return result;
      cMo = dementhon_residual <= lagrange_residual ? dementhon : lagrange;
      result.from_first_estimate = true;
    }
    pose.computePose(vpPose::VIRTUAL_VS, cMo);
  } catch (const vpException&) {
    have_previous_ = false;
    return result;
  }
  result.cMo = fromVisp(cMo);
  result.residual_px = reprojectionResidual(result.cMo, dot_centers_, dot_pixels, intrinsics);
  result.valid = std::isfinite(result.residual_px);
  have_previous_ = result.valid;
  previous_ = result.cMo;
  return result;
}

}  // namespace baxter
