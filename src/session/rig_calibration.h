// Calibrating the rig by drawing (the scenario's session.calibration): the
// hand camera's mount on the left hand and the pen's tip in the right
// gripper, re-estimated on the robot itself.
//
// 1. The hand camera looks at the fixed sheet from the initial pose and
//    from poses turned about the sheet's centre; the sheet's pose in each
//    picture and the hand's pose in each give the camera's mount (eye in
//    hand, solveEyeInHand).
// 2. With that mount the sheet is estimated as a drawing's would be, and
//    the pen draws small circles at known places of the sheet. The final
//    picture shows where each landed on the paper (against the dots, which
//    no mount error moves); their mean offset, turned into the pen's own
//    frame, is the pen tip's offset from its model.
//
// What the marks measure is where the pen lands against where the sheet's
// estimate from the initial pose put it: a residual error of the mount's
// translation moves that estimate by a fixed amount and is taken into the
// pen's offset with it. The drawings of later runs (from the same initial
// pose) land where they should all the same; the calibration file says how
// well each part was determined.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "backend/robot_backend.h"
#include "model/robot_model.h"
#include "vision/sheet_estimation.h"

namespace baxter {

struct RigCalibrationConfig {
  // Pictures of the sheet for the camera's mount, the initial pose's among
  // them, and how far the camera turns about the sheet's centre between
  // them (rad): about the camera's x and y, both diagonals and its axis.
  int views = 9;
  double view_turn = 15.0 * M_PI / 180.0;
  // The marks: circles of mark_diameter, at the corners of a rectangle of
  // marks_spacing centred on the drawing's centre and at its centre (calibrate),
  // or at the corners of the drawing grown by marks_margin (run --calibrate,
  // where the drawing follows on the same sheet).
  double mark_diameter = 0.008;                     // m
  std::array<double, 2> marks_spacing{0.12, 0.08};  // m
  double marks_margin = 0.025;                      // m
  double mark_search = 0.02;                        // m: a mark is looked for this far around its place
  double max_speed = 0.03;                          // m/s, the pen's speed along a mark

  template <class Archive>
  void serialize(Archive& a) {
    a.integer("views", views, 3, 30);
    a.scaled("view_turn_deg", view_turn, 180.0 / M_PI, 2, 30);
    a.scaled("mark_diameter_mm", mark_diameter, 1000.0, 3, 30);
    a.scaledPair("marks_spacing_mm", marks_spacing[0], marks_spacing[1], 1000.0, 20, 300);
    a.scaled("marks_margin_mm", marks_margin, 1000.0, 5, 100);
    a.scaled("mark_search_mm", mark_search, 1000.0, 2, 60);
    a.number("max_speed", max_speed, 0.005, 0.2);
  }
};

// What a calibration found: the file later runs load (run --calibration).
struct RigCalibration {
  // The hand camera in the left hand's frame (left_hand to
  // left_hand_camera, as the URDF's left_hand_camera_joint has it), mm and
  // the URDF's roll, pitch, yaw in degrees.
  Eigen::Vector3d hand_camera_xyz_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d hand_camera_rpy_deg = Eigen::Vector3d::Zero();
  // mm, where the pen's tip is from the model's, in the pen's frame (z along
  // the pen): the marks give x and y; z (the pen's length) is left at 0,
  // for the touch and the force to find the paper.
  Eigen::Vector3d pen_tip_offset_mm = Eigen::Vector3d::Zero();
  // How well: the views used and the sheet's spread over them
  // (HandEyeSolution), the widest turn between them; the marks found and
  // what the offset leaves of them (the largest distance of a mark from
  // its place once the offset is taken off) and the turn of their pattern
  // (degrees: what the mount's yaw left).
  int views = 0;
  double sheet_spread_mm = 0.0;
  double sheet_spread_deg = 0.0;
  double widest_turn_deg = 0.0;
  int marks = 0;
  double marks_residual_mm = 0.0;
  double marks_turn_deg = 0.0;

  Eigen::Isometry3d handCamera() const;
  void setHandCamera(const Eigen::Isometry3d& eMc);

  template <class Archive>
  void serialize(Archive& a) {
    a.point("hand_camera_xyz_mm", hand_camera_xyz_mm, -500, 500);
    a.point("hand_camera_rpy_deg", hand_camera_rpy_deg, -180, 180);
    a.point("pen_tip_offset_mm", pen_tip_offset_mm, -50, 50);
    a.group("measured", [&](auto& m) {
      m.integer("views", views, 0, 1000);
      m.number("sheet_spread_mm", sheet_spread_mm, 0, 1e6);
      m.number("sheet_spread_deg", sheet_spread_deg, 0, 360);
      m.number("widest_turn_deg", widest_turn_deg, 0, 360);
      m.integer("marks", marks, 0, 1000);
      m.number("marks_residual_mm", marks_residual_mm, 0, 1e6);
      m.number("marks_turn_deg", marks_turn_deg, -360, 360);
    });
  }
};

// One look at the sheet for the camera's mount (DrawingSession::handEyeViews).
struct HandEyeView {
  // The camera's move from the initial pose, in its own frame (the
  // identity for the initial pose).
  Eigen::Isometry3d move = Eigen::Isometry3d::Identity();
  bool reached = false;  // false: out of the left arm's reach, not looked from
  bool found = false;    // the four dots, from here
  // What the look saw: the sheet in the camera's frame (seen.cMo), its
  // picture and the dots in it.
  SheetEstimate seen;
  Eigen::Isometry3d rMe = Eigen::Isometry3d::Identity();  // the left hand in the robot's base frame
  std::string outcome;                                    // what the look saw, when it did not find the dots
};

// The camera's moves of the views after the initial pose's: turns by
// config.view_turn about the sheet's centre (centre, in the camera's frame)
// about the camera's x and y axes, the diagonals between them and its own
// axis, in that order, views - 1 of them.
std::vector<Eigen::Isometry3d> handEyeMoves(const RigCalibrationConfig& config,
                                            const Eigen::Vector3d& centre);

// The robot's model with a calibration's hand camera and pen tip: the fixed
// joints left_hand_camera_joint and right_pen_tip_joint moved, so that every
// chain built from it (the camera's, the pen's, the controller's) has them.
RobotModel calibratedModel(const RobotModel& model, const RigCalibration& calibration);
// The model's own hand camera and pen tip, as a calibration that changes
// nothing.
RigCalibration modelCalibration(const RobotModel& model);

// Reads a calibration file (YAML, as saveRigCalibration writes it); throws
// naming the file, the line and the field.
RigCalibration loadRigCalibration(const std::string& path);
// Writes it, with a comment on what each field is.
void saveRigCalibration(const std::string& path, const RigCalibration& calibration);

}  // namespace baxter
