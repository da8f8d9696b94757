// The sheet plane by touch (the thesis's section 8.2): the pen goes to three
// dots under force-controlled height until it presses the paper, and the
// three contact points give the plane. It refines the visual estimate where
// touch is better (height and tilt) and, touching the true dots, stands for
// the thesis's hand-guided reference estimate.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <functional>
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
  // m: how far the pressing pen tip sinks into the paper (the felt tip, the
  // paper and the board under it), taken out of each contact point so that
  // the touched plane is the paper's surface. Measured in the twin's default
  // scene (height error of the touched plane against the truth): 1.24 mm at
  // 2.2 N, 1.40 mm at 4.0 N, 1.39 mm at 4.2 N; on a robot, touch a sheet
  // whose height is known.
  double indentation = 0.0013;

  // The scenario's session.sheet_estimate.touch.
  template <class Archive>
  void serialize(Archive& a) {
    a.scaled("approach_height_mm", approach_height, 1000.0, 5, 200);
    a.scaled("descent_speed_mm_s", descent_speed, 1000.0, 1, 100);
    a.scaled("max_depth_mm", max_depth, 1000.0, 5, 300);
    a.number("contact_force_n", contact_force, 0.2, 20);
    a.number("settle_time_s", settle_time, 0, 5);
    a.number("timeout_s", timeout, 1, 120);
    a.number("move_joint_speed", move_joint_speed, 0.05, 2);
    a.scaled("indentation_mm", indentation, 1000.0, 0, 10);
  }
};

// The sheet frame from three points on it: p1 upper-left, p2 upper-right,
// p3 lower-left dot (x from p1 to p2, z into the paper, origin midway
// between p2 and p3, i.e. the centre of the drawing zone).
Eigen::Isometry3d sheetFromThreePoints(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                                       const Eigen::Vector3d& p3);

// The plane through three points, as a frame whose z is its normal (on the
// side of `into`) and whose origin is their centroid; its x and y are of no
// meaning. For refineWithTouchedPlane.
Eigen::Isometry3d planeThroughPoints(const std::array<Eigen::Vector3d, 3>& points,
                                     const Eigen::Vector3d& into);

// The visual estimate with its height and tilt taken from the touched plane,
// its position in the plane and its yaw kept.
Eigen::Isometry3d refineWithTouchedPlane(const Eigen::Isometry3d& visual, const Eigen::Isometry3d& touched);

// The result of touching.
struct TouchResult {
  // m, robot base frame, upper-left, upper-right, lower-left: the pen tip
  // over the settle time, less the indentation.
  std::array<Eigen::Vector3d, 3> contacts;
  std::array<double, 3> forces{};                         // N, the mean pressing force estimate there
  Eigen::Isometry3d rMo = Eigen::Isometry3d::Identity();  // from the three contacts
};

// Touches the three points (robot frame, on the paper; the pen approaches
// along pen_axis, which points into the paper) with a force-controlled
// height controller; returns the contacts. Throws std::runtime_error when a
// point is not reached within the timeout. each_tick, when given, is called
// after every control tick with the dot being touched (0-2); it may throw to
// end the touch (a stop request, a robot fault). point_names name the
// points in messages ("upper-left dot", ... by default).
TouchResult touchThreePoints(RobotBackend& robot, DrawingController& controller, const ArmChain& pen_chain,
                             const std::array<Eigen::Vector3d, 3>& points,
                             const Eigen::Isometry3d& believed_rMo,
                             const Eigen::Matrix<double, 7, 1>& left_hold, const HapticConfig& config = {},
                             const std::function<void(int dot)>& each_tick = {},
                             const std::array<std::string, 3>* point_names = nullptr);

}  // namespace baxter
