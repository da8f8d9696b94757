// The operational-space impedance controller in the twin: it follows a line
// in the air, finds a sheet lower than believed and keeps the true pen force
// in the band; and, against the thesis's controllers on the thesis's shapes
// (a rectangle at 0.1 m/s, a circle at 0.05 m/s), how each one draws.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "control_support.h"
#include "mujoco_twin.h"

namespace baxter {
namespace {

using test::kNominalSheet;

TEST(Impedance, FollowsALineInTheAir) {
  test::ControlRig rig(TwinConfig{}, test::configFor(ControllerType::kImpedance), kNominalSheet);
  const test::LineFigures f = test::followLineInTheAir(rig);
  test::expectSafeRun(rig);
  // 2000 N/m in the plane against what torque mode leaves to the controller
  // (gear friction, most of it taken out by the effort feedback; Baxter's
  // gravity model error): about a millimetre of standing error, and a lag
  // along the line like the joint controllers'.
  EXPECT_LT(f.worst_tracking, 0.005);
  EXPECT_LT(f.worst_path, 0.0015);
  EXPECT_LT(f.final_error, 0.0015);
}

TEST(Impedance, FindsALowSheetAndKeepsTheTrueForceInTheBand) {
  const ForceAdaptiveHeightConfig band;  // the thesis's [3.5, 5] N
  const std::vector<test::StrokeForce> strokes = test::drawTwoStrokesOnALowSheet(
      ControllerType::kImpedance, band.contact_force_min, band.contact_force_max);
  ASSERT_EQ(strokes.size(), 2u);
  int ticks = 0, in_band = 0;
  for (const test::StrokeForce& s : strokes) {
    EXPECT_GT(s.ticks, 0) << "stroke " << s.stroke + 1 << " never touched the paper";
    EXPECT_LT(s.max_force, 8.0);
    EXPECT_NEAR(s.mean_force, ImpedanceConfig{}.contact_force, 0.5);
    ticks += s.ticks;
    in_band += s.in_band;
  }
  // The equilibrium lands at 3 cm/s, slower than Algorithm 4's 6 cm/s; the
  // second stroke starts at the height the first found.
  EXPECT_GT(strokes[0].first_contact_delay, 0.5);
  EXPECT_LT(strokes[0].first_contact_delay, 1.5);
  EXPECT_LT(strokes[1].first_contact_delay, 0.05);
  EXPECT_GE(static_cast<double>(in_band) / ticks, 0.9);
}

// What one drawing of a shape gave, from the true pen tip.
struct ShapeFigures {
  double worst_path = 0.0;       // m, largest distance of the pen from the shape while drawing
  double rms_path = 0.0;         // m
  double corner_rounding = 0.0;  // m, rectangle: mean distance from a corner to the nearest pen point
  double mean_radius = 0.0;      // m, circle
  double radius_spread = 0.0;    // m, circle: largest minus smallest radius
  double inked = 0.0;            // share of the drawing time with the pen pressing above the ink threshold
  double mean_force = 0.0;       // N, true, while pressing
  double max_force = 0.0;        // N, true
};

// Distance from p to the segment a-b.
double segmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

// Draws a closed polygon (rectangle) or a circle on the nominal sheet, where
// the controller believes it, and measures the pen's path.
ShapeFigures drawShape(ControllerType type, bool circle) {
  test::ControlRig rig(TwinConfig{}, test::configFor(type), kNominalSheet);
  const double half_x = 0.05, half_y = 0.025, radius = 0.05;
  std::vector<Eigen::Vector3d> corners;
  std::vector<PenSample> shape;
  Eigen::Vector3d start;
  if (circle) {
    // The thesis's fast circle: 10 cm across at 0.05 m/s, from its leftmost
    // point, clockwise as the drawing is read (sheet y points down).
    start = Eigen::Vector3d(-radius, 0, 0);
    const double speed = 0.05;
    const int ticks = static_cast<int>(2 * M_PI * radius / speed / 0.002);
    for (int t = 1; t <= ticks; ++t) {
      const double angle = M_PI + 2 * M_PI * t / ticks;
      PenSample sample;
      sample.position = Eigen::Vector3d(radius * std::cos(angle), radius * std::sin(angle), 0);
      const double w = 2 * M_PI / (ticks * 0.002);
      sample.velocity = Eigen::Vector3d(-radius * w * std::sin(angle), radius * w * std::cos(angle), 0);
      sample.drawing = true;
      sample.stroke = 0;
      shape.push_back(sample);
    }
  } else {
    // The thesis's fast rectangle at a third of its size (10 x 5 cm) and its
    // speed, 0.1 m/s, from the upper-left corner, clockwise.
    corners = {{-half_x, -half_y, 0}, {half_x, -half_y, 0}, {half_x, half_y, 0}, {-half_x, half_y, 0}};
    start = corners[0];
    for (int side = 0; side < 4; ++side) {
      test::appendLine(shape, corners[side], corners[(side + 1) % 4], 0.1, true);
    }
  }
  const Eigen::Vector3d up(0, 0, -0.02);
  rig.placePen(start + up);
  std::vector<PenSample> samples;
  // Long enough for the thesis's torque gains, which leave the arm
  // underdamped, to let the swing after the placement die and to come down
  // without being thrown onto the paper (the session holds the pen above
  // each stroke for them, PlanningConfig::settle_distance).
  test::appendHold(samples, start + up, 1.5, false);
  test::appendSmoothMove(samples, start + up, start, 1.0);
  test::appendHold(samples, start, 0.2, false);
  const std::size_t shape_start = samples.size();
  samples.insert(samples.end(), shape.begin(), shape.end());
  const std::size_t shape_end = samples.size();
  test::appendSmoothMove(samples, start, start + up, 0.4);
  rig.run(samples);
  test::expectSafeRun(rig);

  ShapeFigures f;
  const std::vector<test::ControlTick>& log = rig.log();
  const double ink = InkConfig{}.force_threshold;
  std::vector<Eigen::Vector2d> path;
  double radius_min = 1e9, radius_max = 0, squared = 0;
  int pressing = 0;
  for (std::size_t i = shape_start; i < std::min(shape_end, log.size()); ++i) {
    const Eigen::Vector2d p = log[i].tip_in_sheet.head<2>();
    path.push_back(p);
    double distance = 0;
    if (circle) {
      const double r = p.norm();
      f.mean_radius += r;
      radius_min = std::min(radius_min, r);
      radius_max = std::max(radius_max, r);
      distance = std::abs(r - radius);
    } else {
      distance = 1e9;
      for (int side = 0; side < 4; ++side) {
        distance = std::min(distance,
                            segmentDistance(p, corners[side].head<2>(), corners[(side + 1) % 4].head<2>()));
      }
    }
    f.worst_path = std::max(f.worst_path, distance);
    squared += distance * distance;
    f.max_force = std::max(f.max_force, log[i].true_force);
    if (log[i].true_force > ink) {
      ++pressing;
      f.mean_force += log[i].true_force;
    }
  }
  const double n = static_cast<double>(path.size());
  f.rms_path = std::sqrt(squared / n);
  f.inked = pressing / n;
  f.mean_force = pressing > 0 ? f.mean_force / pressing : 0.0;
  if (circle) {
    f.mean_radius /= n;
    f.radius_spread = radius_max - radius_min;
  } else {
    for (const Eigen::Vector3d& corner : corners) {
      double nearest = 1e9;
      for (const Eigen::Vector2d& p : path) nearest = std::min(nearest, (p - corner.head<2>()).norm());
      f.corner_rounding += nearest / 4;
    }
  }
  return f;
}

// One of the thesis's shapes drawn by one controller on the sheet where it
// is believed to be; the figures print as one row of a comparison.
class ThesisShapes : public ::testing::TestWithParam<ControllerType> {
 protected:
  static void print(const char* shape, const ShapeFigures& f, bool circle) {
    std::cout << controllerTypeName(GetParam()) << " controller, " << shape << ": ";
    if (circle) {
      std::cout << "mean radius " << f.mean_radius * 1000 << " mm (spread " << f.radius_spread * 1000
                << " mm), ";
    } else {
      std::cout << "corners " << f.corner_rounding * 1000 << " mm from the path, ";
    }
    std::cout << "path within " << f.worst_path * 1000 << " mm of the shape (rms " << f.rms_path * 1000
              << " mm), inked " << f.inked * 100 << " % of the time, force " << f.mean_force << " N mean, "
              << f.max_force << " N max\n";
  }
};

TEST_P(ThesisShapes, FastRectangle) {
  const ShapeFigures f = drawShape(GetParam(), false);
  print("rectangle 10 x 5 cm at 0.1 m/s", f, false);
  switch (GetParam()) {
    case ControllerType::kPosition:  // the plan's height is the believed paper: it barely touches
    case ControllerType::kVelocity:  // the stiff joint loops overshoot each corner by a few mm
      EXPECT_LT(f.rms_path, 0.003);
      EXPECT_LT(f.corner_rounding, 0.002);
      break;
    case ControllerType::kJointTorque:  // the thesis's: corners cut, sides inclined
      EXPECT_GT(f.corner_rounding, 0.003);
      EXPECT_GT(f.inked, 0.9);
      EXPECT_LT(f.max_force, 20.0);
      break;
    case ControllerType::kImpedance:
      EXPECT_GT(f.inked, 0.95);
      EXPECT_LT(f.rms_path, 0.002);
      EXPECT_LT(f.worst_path, 0.005);
      break;
  }
  if (GetParam() == ControllerType::kVelocity) {
    EXPECT_GT(f.inked, 0.9);
  }
}

TEST_P(ThesisShapes, FastCircle) {
  const ShapeFigures f = drawShape(GetParam(), true);
  print("circle 10 cm across at 0.05 m/s", f, true);
  switch (GetParam()) {
    case ControllerType::kPosition:
    case ControllerType::kVelocity:
      EXPECT_NEAR(f.mean_radius, 0.05, 0.002);
      break;
    case ControllerType::kJointTorque:
      // The thesis saw fast circles smaller than asked: the lag of its
      // torque gains draws the circle inside the one asked for.
      EXPECT_GT(f.mean_radius, 0.030);
      EXPECT_LT(f.mean_radius, 0.048);
      EXPECT_GT(f.inked, 0.9);
      EXPECT_LT(f.max_force, 20.0);
      break;
    case ControllerType::kImpedance:
      EXPECT_NEAR(f.mean_radius, 0.05, 0.001);
      EXPECT_GT(f.inked, 0.95);
      EXPECT_LT(f.worst_path, 0.003);
      break;
  }
  if (GetParam() == ControllerType::kVelocity) {
    EXPECT_GT(f.inked, 0.9);
  }
}

INSTANTIATE_TEST_SUITE_P(EveryController, ThesisShapes,
                         ::testing::Values(ControllerType::kPosition, ControllerType::kVelocity,
                                           ControllerType::kJointTorque, ControllerType::kImpedance),
                         [](const ::testing::TestParamInfo<ControllerType>& info) {
                           return std::string(controllerTypeName(info.param));
                         });

}  // namespace
}  // namespace baxter
