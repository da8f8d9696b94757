// The sheet plane by touch (the thesis's section 8.2): the pen goes to three
// dots under force-controlled height until it presses the paper, and the
// three contact points give the plane. It refines the visual estimate where
// touch is better (height and tilt) and, touching the true dots, stands for
// the thesis's hand-guided reference estimate.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>

#include "backend/robot_backend.h"
#include "control/drawing_controller.h"

namespace baxter {

struct HapticConfig {
  double approach_height = 0.03;  // m above the believed paper before going down
  double descent_speed = 0.01;    // m/s of the reference into the paper while touching
  double max_depth = 0.10;        // m below the believed paper at most (the thesis's dz_max)
  double contact_force = 2.0;     // N of estimated pressing force that counts as contact
  double settle_time = 0.3;       // s the force must stay above contact_force
  double timeout = 15.0;          // s per dot
  double move_joint_speed = 0.4;  // rad/s of the moves between dots
};

// The sheet frame from three points on it: p1 upper-left, p2 upper-right,
// p3 lower-left dot (x from p1 to p2, z into the paper, origin midway
// between p2 and p3, i.e. the centre of the drawing zone).
Eigen::Isometry3d sheetFromThreePoints(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                                       const Eigen::Vector3d& p3);

// The visual estimate with its height and tilt taken from the touched plane,
// its position in the plane and its yaw kept.
Eigen::Isometry3d refineWithTouchedPlane(const Eigen::Isometry3d& visual, const Eigen::Isometry3d& touched);

// The result of touching.
struct TouchResult {
  std::array<Eigen::Vector3d, 3> contacts;  // m, robot base frame, upper-left, upper-right, lower-left
  Eigen::Isometry3d rMo = Eigen::Isometry3d::Identity();  // from the three contacts
};

// Touches the three points (robot frame, on the paper; the pen approaches
// along pen_axis, which points into the paper) with a force-controlled
// height controller; returns the contacts. Throws std::runtime_error when a
// point is not reached within the timeout.
TouchResult touchThreePoints(RobotBackend& robot, DrawingController& controller, const ArmChain& pen_chain,
                             const std::array<Eigen::Vector3d, 3>& points,
                             const Eigen::Isometry3d& believed_rMo,
                             const Eigen::Matrix<double, 7, 1>& left_hold, const HapticConfig& config = {});

}  // namespace baxter
