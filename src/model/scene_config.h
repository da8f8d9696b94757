// The physical set-up the robot draws in: table, drawing board, sheet with
// its four dots, and the left hand camera. Plain data, SI units, shared by
// the simulation (which builds it) and the core (which only believes it).
#pragma once

#include <Eigen/Geometry>
#include <array>

#include "model/pinhole_camera.h"

namespace baxter {

// The table in front of the robot; a box whose top is at top_height.
struct TableConfig {
  double top_height = -0.21;  // m, z of the top surface in the robot base frame
  double center_x = 0.70;     // m
  double center_y = 0.0;      // m
  double length_x = 0.80;     // m
  double width_y = 1.40;      // m
};

// The sheet of paper and its dots.
//
// The sheet frame o has its origin at the centre of the drawing zone on the
// paper surface, x to the right and y down as one reads the drawing from the
// robot's side (top of the drawing away from the robot), and z into the paper.
struct SheetConfig {
  double width = 0.420;             // m, along sheet x (A3 landscape)
  double height = 0.297;            // m, along sheet y
  double paper_thickness = 0.0002;  // m
  double board_thickness = 0.010;   // m, the drawing board under the paper
  double dot_diameter = 0.015;      // m
  double dot_spacing_x = 0.380;     // m, between dot centres along x
  double dot_spacing_y = 0.250;     // m, between dot centres along y
  // Centre of the drawing zone (sheet frame origin) in the robot base frame.
  Eigen::Vector3d center{0.62, -0.10, -0.21 + 0.010 + 0.0002};
  double yaw = 0.0;           // rad, about the table normal, from the nominal orientation
  double tilt_about_x = 0.0;  // rad, about the sheet's own x axis
  double tilt_about_y = 0.0;  // rad, about the sheet's own y axis
  int texture_px_per_mm = 4;  // resolution of the paper (and ink) texture

  // rMo: the sheet frame in the robot base frame.
  Eigen::Isometry3d robotMsheet() const;
  // The four dot centres in the sheet frame, clockwise from the upper-left.
  std::array<Eigen::Vector3d, 4> dotCenters() const;
  // Raises or lowers the sheet so that the lowest corner of its drawing
  // board rests on a table top at height table_top (m): a tilted board
  // propped up on the table rather than sunk into it.
  void restOnTable(double table_top);
};

// Everything in the scene the robot draws in.
struct SceneConfig {
  TableConfig table;
  SheetConfig sheet;
  CameraIntrinsics left_hand_camera;
};

// The series elastic actuators between each arm motor and its link.
struct SeriesElasticConfig {
  // N·m/rad, order s0 s1 e0 e1 w0 w1 w2. Commonly quoted, unverified values
  // (the Hardware Specifications page could not be checked).
  std::array<double, 7> spring_stiffness{843, 843, 843, 843, 250, 250, 250};
  // kg·m^2, reflected rotor inertia on the motor side.
  std::array<double, 7> motor_armature{0.15, 0.15, 0.10, 0.10, 0.02, 0.02, 0.02};
  // N·m·s/rad, viscous friction of the gear train on the motor side.
  std::array<double, 7> motor_damping{2.0, 2.0, 1.5, 1.5, 0.3, 0.3, 0.3};
  // N·m, dry friction of each gear train (static and sliding), after the
  // figures Klampt fitted to Rethink data, rounded.
  std::array<double, 7> motor_friction{1.0, 2.0, 2.0, 1.0, 1.5, 1.2, 0.1};
  // N·m, what each motor can deliver. Above the URDF's effort limits (which
  // Baxter enforces on user commands) for s1: the real shoulder carries part
  // of the arm's weight on a support spring, which baxter_simulator also
  // stands for with a 100 N·m s1 limit (baxter_common pull request 45).
  std::array<double, 7> motor_torque_limit{50, 100, 50, 50, 15, 15, 15};
  // N·m·s/rad, internal damping of the spring itself.
  std::array<double, 7> spring_damping{1.0, 1.0, 1.0, 1.0, 0.2, 0.2, 0.2};
};

}  // namespace baxter
