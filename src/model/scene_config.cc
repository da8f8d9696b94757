#include "model/scene_config.h"

#include <algorithm>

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

void SheetConfig::restOnTable(double table_top) {
  // The board's underside corners (the MJCF adds a 2 cm border).
  const Eigen::Isometry3d pose = robotMsheet();
  double lowest = 1e9;
  for (const double x : {-1.0, 1.0}) {
    for (const double y : {-1.0, 1.0}) {
      const Eigen::Vector3d corner(x * (width / 2 + 0.02), y * (height / 2 + 0.02),
                                   paper_thickness + board_thickness);
      lowest = std::min(lowest, (pose * corner).z());
    }
  }
  center.z() += table_top - lowest;
}

std::array<Eigen::Vector3d, 4> SheetConfig::dotCenters() const {
  const double x = dot_spacing_x / 2;
  const double y = dot_spacing_y / 2;
  return {Eigen::Vector3d(-x, -y, 0), Eigen::Vector3d(x, -y, 0), Eigen::Vector3d(x, y, 0),
          Eigen::Vector3d(-x, y, 0)};
}

}  // namespace baxter
