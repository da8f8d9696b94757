// How a session has the sheet's pose (the scenario's session.sheet_estimate):
// from the hand camera (the thesis's visual estimate), from the pen touching
// three of the dots (the thesis's haptic estimate, section 8.2: the plane of
// the three contacts), the camera's estimate with its height and tilt taken
// from the touched plane, or a pose measured by hand and given in the
// scenario. A believed offset moves the estimate before anything uses it:
// a sheet believed apart from where it is, to see what the touch and the
// controllers make of it.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <utility>

#include "control/controller_config.h"
#include "vision/haptic_sheet.h"

namespace baxter {

enum class SheetEstimateMethod { kVisual, kTouch, kVisualThenTouch, kGiven };

// Where visual_then_touch touches: three points of the drawing's own strokes
// (within the pen's reach whenever the drawing is, spread as far apart as
// the drawing goes, and the touch's ink falls on a line about to be drawn;
// for a drawing nearly straight the tilt across it stays the camera's, and
// a drawing smaller than 2 cm touches the dots), or the three dots
// (the thesis; touch always touches the dots, whose places give the frame).
enum class TouchPoints { kDrawing, kDots };

inline constexpr std::pair<TouchPoints, const char*> kTouchPointNames[] = {{TouchPoints::kDrawing, "drawing"},
                                                                           {TouchPoints::kDots, "dots"}};

inline constexpr std::pair<SheetEstimateMethod, const char*> kSheetEstimateMethodNames[] = {
    {SheetEstimateMethod::kVisual, "visual"},
    {SheetEstimateMethod::kTouch, "touch"},
    {SheetEstimateMethod::kVisualThenTouch, "visual_then_touch"},
    {SheetEstimateMethod::kGiven, "given"}};

inline const char* sheetEstimateMethodName(SheetEstimateMethod method) {
  for (const auto& [value, name] : kSheetEstimateMethodNames)
    if (value == method) return name;
  return "";
}

inline bool touchesTheSheet(SheetEstimateMethod method) {
  return method == SheetEstimateMethod::kTouch || method == SheetEstimateMethod::kVisualThenTouch;
}

// The controllers that can touch: those with a force to feel the paper by.
inline constexpr std::pair<ControllerType, const char*> kTouchControllerNames[] = {
    {ControllerType::kVelocity, "velocity"},
    {ControllerType::kJointTorque, "torque"},
    {ControllerType::kImpedance, "impedance"}};

struct SheetEstimateChoice {
  // The default: measured in the twin (README, "The sheet by camera and by
  // touch"), the camera's estimate with the touched plane is the best of
  // the four whenever the camera's mount or the believed sheet is off.
  SheetEstimateMethod method = SheetEstimateMethod::kVisualThenTouch;
  // given: the drawing zone's centre in the robot's base frame (mm) and the
  // sheet frame's roll, pitch and yaw about the base's fixed x, y and z
  // (degrees; z into the paper, x from the upper-left to the upper-right
  // dot). The camera is then used for the final picture only.
  Eigen::Vector3d given_position_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d given_rpy_deg = Eigen::Vector3d(180, 0, 0);
  // The estimate (the camera's or the given one) as believed: moved by
  // this in the sheet's own frame (mm; z into the paper, so -30 is 3 cm
  // above it) and turned by this about the sheet's x, y, z (degrees) before
  // the touch and the drawing use it. 0 on a real robot.
  Eigen::Vector3d believed_offset_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d believed_rotation_deg = Eigen::Vector3d::Zero();
  // touch, visual_then_touch: the controller the pen touches with (its
  // default settings, not the drawing controller's) and how it touches. The
  // impedance controller by default: the velocity controller behind the
  // thesis's lagging velocity loop (twin.joint_control
  // velocity_mode_time_constant 0.1 s) overshoots onto the paper and its
  // guard stops it at 20 N.
  ControllerType touch_controller = ControllerType::kImpedance;
  TouchPoints touch_points = TouchPoints::kDrawing;
  HapticConfig touch;

  // The given pose (rMo).
  Eigen::Isometry3d givenPose() const { return pose(given_position_mm, given_rpy_deg); }
  // An estimate as believed (believed_offset_mm, believed_rotation_deg).
  Eigen::Isometry3d believed(const Eigen::Isometry3d& rMo) const {
    return rMo * pose(believed_offset_mm, believed_rotation_deg);
  }
  // A pose from a position (mm) and a roll, pitch and yaw about the fixed
  // x, y and z axes (degrees).
  static Eigen::Isometry3d pose(const Eigen::Vector3d& position_mm, const Eigen::Vector3d& rpy_deg) {
    const Eigen::Vector3d r = rpy_deg * M_PI / 180.0;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = (Eigen::AngleAxisd(r.z(), Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(r.x(), Eigen::Vector3d::UnitX()))
                        .toRotationMatrix();
    pose.translation() = position_mm / 1000.0;
    return pose;
  }

  template <class Archive>
  void serialize(Archive& a) {
    a.choice("method", method, kSheetEstimateMethodNames);
    a.point("given_position_mm", given_position_mm, -3000, 3000);
    a.point("given_rpy_deg", given_rpy_deg, -360, 360);
    a.point("believed_offset_mm", believed_offset_mm, -200, 200);
    a.point("believed_rotation_deg", believed_rotation_deg, -45, 45);
    a.choice("touch_controller", touch_controller, kTouchControllerNames);
    a.choice("touch_points", touch_points, kTouchPointNames);
    a.object("touch", touch);
    a.check(method != SheetEstimateMethod::kGiven || given_position_mm.norm() > 0, "given_position_mm",
            "method given needs the sheet's position in the robot's base frame");
  }
};

}  // namespace baxter
