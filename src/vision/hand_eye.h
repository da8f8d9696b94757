// Eye-in-hand calibration: the hand camera's mount on the left hand from
// pictures of the fixed sheet taken from several poses of the arm (ViSP's
// vpHandEyeCalibration, Tsai's rotation and a least-squares translation
// refined by virtual visual servoing).
#pragma once

#include <Eigen/Geometry>
#include <vector>

namespace baxter {

struct HandEyeSolution {
  bool solved = false;
  Eigen::Isometry3d eMc = Eigen::Isometry3d::Identity();  // the camera in the hand's frame
  // How far the sheet's pose in the robot frame, rMe_i · eMc · cMo_i, moves
  // from view to view about its mean (mm, degrees, largest): the sheet
  // does not move, so with a perfect mount and perfect pictures both are 0.
  double sheet_spread_mm = 0.0;
  double sheet_spread_deg = 0.0;
  // The widest turn between two views, degrees: below a few degrees the
  // mount's translation is not determined.
  double widest_turn_deg = 0.0;
};

// cMo[i]: the sheet in the camera's frame seen from the hand at rMe[i] (robot
// base frame). At least three views, turned about two different axes.
HandEyeSolution solveEyeInHand(const std::vector<Eigen::Isometry3d>& cMo,
                               const std::vector<Eigen::Isometry3d>& rMe);

// The largest distance (m) and angle (rad) of poses from their mean (the
// mean rotation by the normalised sum of quaternions).
void poseSpread(const std::vector<Eigen::Isometry3d>& poses, double& distance, double& angle);

}  // namespace baxter
