#include "scene_config.h"

namespace baxter {

Eigen::Isometry3d SheetConfig::robotMsheet() const {
  // Nominal orientation: sheet x along robot -y, sheet y along robot -x,
  // sheet z down into the table.
  Eigen::Matrix3d nominal;
  nominal << 0, -1, 0, -1, 0, 0, 0, 0, -1;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * nominal *
                  Eigen::AngleAxisd(tilt_about_x, Eigen::Vector3d::UnitX()).toRotationMatrix() *
                  Eigen::AngleAxisd(tilt_about_y, Eigen::Vector3d::UnitY()).toRotationMatrix();
  pose.translation() = center;
  return pose;
}

std::array<Eigen::Vector3d, 4> SheetConfig::dotCenters() const {
  const double x = dot_spacing_x / 2;
  const double y = dot_spacing_y / 2;
  return {Eigen::Vector3d(-x, -y, 0), Eigen::Vector3d(x, -y, 0), Eigen::Vector3d(x, y, 0),
          Eigen::Vector3d(-x, y, 0)};
}

}  // namespace baxter
