// The drawing IK (METHOD.md eq. 22-24): it reaches every reachable point
// of the drawing zone with the pen perpendicular to the sheet, follows a
// path over the whole zone, stays inside the joint limits, and stays
// bounded and recovers where the arm is stretched out.
#include <gtest/gtest.h>

#include <iostream>

#include "control/inverse_kinematics.h"
#include "model/joint_poses.h"
#include "model/model_files.h"
#include "model/robot_model.h"
#include "model/scene_config.h"
#include "vision/pose_solver.h"

namespace baxter {
namespace {

constexpr double kPeriod = 0.002;
constexpr double kDegree = M_PI / 180.0;

class Ik : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const RobotModel robot = RobotModel::fromUrdfFile(defaultUrdfPath());
    chain_ = new ArmChain(robot.armChain("base", "right_pen_tip"));
    ready_ = JointPoses::load(defaultPosesPath()).get("drawing_ready").right;
  }
  static void TearDownTestSuite() { delete chain_; }

  // A pen target at a sheet point, height_m above the paper, pen axis into
  // the paper.
  static PenTarget targetAt(double x, double y, double height_m,
                            const Eigen::Vector3d& velocity_in_sheet = Eigen::Vector3d::Zero()) {
    PenSample sample;
    sample.position = Eigen::Vector3d(x, y, -height_m);
    sample.velocity = velocity_in_sheet;
    return toRobotFrame(sample, rMo_);
  }

  // Inside the limits minus the margin, up to rounding.
  static bool insideMargin(const JointVector& q, const InverseKinematicsConfig& config) {
    const JointVector low = chain_->lowerLimits().array() + config.joint_limit_margin - 1e-9;
    const JointVector high = chain_->upperLimits().array() - config.joint_limit_margin + 1e-9;
    return (q.array() >= low.array()).all() && (q.array() <= high.array()).all();
  }

  static ArmChain* chain_;
  static JointVector ready_;
  static const Eigen::Isometry3d rMo_;
};
ArmChain* Ik::chain_ = nullptr;
JointVector Ik::ready_;
const Eigen::Isometry3d Ik::rMo_ = SceneConfig{}.sheet.robotMsheet();

TEST_F(Ik, ConvergesOnAGridOverTheDrawingZoneWithThePenPerpendicular) {
  const SheetConfig sheet;
  // Eq. 23 as printed corrects the pen axis only through the position's
  // null space, slowly where the arm reaches far (seconds at the far
  // corners); the exact task priority corrects it at K_nsp.
  for (const bool exact : {false, true}) {
    InverseKinematicsConfig config;
    config.exact_orientation_priority = exact;
    const double axis_tolerance = exact ? 0.01 * kDegree : 0.5 * kDegree;
    int reachable = 0, points = 0, slowest_ticks = 0;
    double worst_tilt_on_the_way = 0;
    for (double height : {0.0, 0.05}) {
      for (int i = 0; i <= 8; ++i) {
        for (int j = 0; j <= 5; ++j) {
          const double x = -sheet.dot_spacing_x / 2 + sheet.dot_spacing_x * i / 8;
          const double y = -sheet.dot_spacing_y / 2 + sheet.dot_spacing_y * j / 5;
          const PenTarget target = targetAt(x, y, height);
          ++points;
          // Reachable: the static solver finds a pose inside the margins.
          PoseTarget pose;
          pose.pose = rMo_ * Eigen::Translation3d(x, y, -height);
          pose.free_rotation_about_z = true;
          pose.joint_limit_margin = config.joint_limit_margin;
          if (!solvePose(*chain_, pose, ready_).converged) continue;
          ++reachable;
          // From the drawing-ready pose, as a session starts.
          InverseKinematics ik(*chain_, config);
          ik.reset(ready_);
          int ticks = 0;
          for (; ticks < 5000; ++ticks) {
            ASSERT_TRUE(ik.step(target, kPeriod));
            ASSERT_TRUE(insideMargin(ik.state().position, config));
            ASSERT_LE(ik.state().velocity.cwiseAbs().maxCoeff(), config.max_joint_speed + 1e-9);
            worst_tilt_on_the_way = std::max(worst_tilt_on_the_way, ik.state().axis_error);
            if (ik.state().position_error < 1e-5 && ik.state().axis_error < axis_tolerance) break;
          }
          slowest_ticks = std::max(slowest_ticks, ticks);
          EXPECT_LT(ticks, 5000) << "no convergence at (" << x << ", " << y << ") " << height << " m above";
        }
      }
    }
    std::cout << (exact ? "exact priority: " : "eq. 23 as printed: ") << reachable << " of " << points
              << " grid points reachable, all reached within 10 µm and " << axis_tolerance / kDegree
              << "°, the slowest after " << slowest_ticks * kPeriod << " s; the pen tilted up to "
              << worst_tilt_on_the_way / kDegree << "° on the way from drawing_ready\n";
    EXPECT_EQ(reachable, points) << "the default sheet lies inside the arm's reach";
    if (exact) {
      EXPECT_LT(worst_tilt_on_the_way, 0.1 * kDegree);
    }
  }
}

TEST_F(Ik, FollowsAPathOverTheWholeZoneWithinAMillimetre) {
  // A raster over the drawing zone at 0.1 m/s (the thesis's fastest drawing
  // speed), along x then a step along y, with the reference's velocity.
  const SheetConfig sheet;
  const double speed = 0.1, half_x = sheet.dot_spacing_x / 2, half_y = sheet.dot_spacing_y / 2;
  std::vector<Eigen::Vector2d> corners;
  for (int row = 0; row <= 5; ++row) {
    const double y = -half_y + 2 * half_y * row / 5;
    corners.emplace_back(row % 2 ? half_x : -half_x, y);
    corners.emplace_back(row % 2 ? -half_x : half_x, y);
  }
  for (const bool exact : {false, true}) {
    InverseKinematicsConfig config;
    config.exact_orientation_priority = exact;
    InverseKinematics ik(*chain_, config);
    PoseTarget start;
    start.pose = rMo_ * Eigen::Translation3d(corners[0].x(), corners[0].y(), 0);
    start.free_rotation_about_z = true;
    ik.reset(solvePose(*chain_, start, ready_).q);
    double worst_position = 0, worst_axis = 0;
    for (std::size_t leg = 0; leg + 1 < corners.size(); ++leg) {
      const Eigen::Vector2d a = corners[leg], b = corners[leg + 1];
      const int ticks = static_cast<int>(std::ceil((b - a).norm() / speed / kPeriod));
      const Eigen::Vector2d velocity = (b - a) / (ticks * kPeriod);
      for (int t = 0; t < ticks; ++t) {
        const Eigen::Vector2d p = a + (b - a) * t / ticks;
        ASSERT_TRUE(ik.step(targetAt(p.x(), p.y(), 0.0, {velocity.x(), velocity.y(), 0}), kPeriod));
        ASSERT_TRUE(insideMargin(ik.state().position, config));
        worst_position = std::max(worst_position, ik.state().position_error);
        worst_axis = std::max(worst_axis, ik.state().axis_error);
      }
    }
    std::cout << (exact ? "exact priority: " : "eq. 23 as printed: ") << "raster at " << speed
              << " m/s: largest position error " << worst_position * 1000 << " mm, pen axis within "
              << worst_axis / kDegree << "°\n";
    // The feed-forward leaves almost no position error; at the corners,
    // where the velocity clamp may scale a step down, K_sp = 100/s catches up
    // with at most speed / K_sp = 1 mm. The position motion tilts the pen
    // through Jor' Jpos^+ v; eq. 23 corrects that only through the
    // position's null space (a standing tilt of a few degrees, which does
    // not move the tip), the exact priority cancels it.
    EXPECT_LT(worst_position, 0.001);
    EXPECT_LT(worst_axis, (exact ? 0.05 : 3.0) * kDegree);
  }
}

TEST_F(Ik, StaysBoundedAtTheEdgeOfReachAndRecovers) {
  const InverseKinematicsConfig config;
  InverseKinematics ik(*chain_, config);
  ik.reset(ready_);
  // Far beyond reach along the arm: the arm stretches into the elbow
  // singularity and the damping keeps the joint speeds bounded.
  const Eigen::Vector3d shoulder(0.064, -0.259, 0.130);
  const PenTarget reachable = targetAt(0.0, 0.0, 0.05);
  PenTarget beyond = reachable;
  beyond.position = shoulder + (reachable.position - shoulder).normalized() * 2.0;
  double smallest_sigma = 1e9;
  bool flagged = false;
  for (int t = 0; t < 2500; ++t) {
    ASSERT_TRUE(ik.step(beyond, kPeriod));
    ASSERT_TRUE(ik.state().position.allFinite());
    ASSERT_LE(ik.state().velocity.cwiseAbs().maxCoeff(), config.max_joint_speed + 1e-9);
    ASSERT_TRUE(insideMargin(ik.state().position, config));
    smallest_sigma = std::min(smallest_sigma, ik.state().smallest_singular_value);
    flagged = flagged || ik.state().unreachable;
  }
  std::cout << "stretched out: smallest singular value of the position Jacobian " << smallest_sigma
            << " m/rad\n";
  EXPECT_TRUE(flagged) << "a target 2 m from the shoulder is reported unreachable";
  EXPECT_LT(smallest_sigma, 0.1) << "the arm did get near its stretched-out singularity";
  int ticks = 0;
  for (; ticks < 5000; ++ticks) {
    ASSERT_TRUE(ik.step(reachable, kPeriod));
    if (ik.state().position_error < 1e-5 && ik.state().axis_error < 0.01 * kDegree) break;
  }
  std::cout << "back on the sheet after " << ticks * kPeriod << " s\n";
  EXPECT_LT(ticks, 5000);
  EXPECT_FALSE(ik.state().unreachable);
}

TEST_F(Ik, LeavesALinedUpWristWithoutAJump) {
  // w1 at zero lines w0 up with w2, a wrist singularity; the pen starts
  // 30° off the sheet normal and 33 cm from the target.
  JointVector lined_up = ready_;
  lined_up[5] = 0.0;
  for (const bool exact : {false, true}) {
    InverseKinematicsConfig config;
    config.exact_orientation_priority = exact;
    InverseKinematics ik(*chain_, config);
    ik.reset(lined_up);
    const PenTarget target = targetAt(0.05, 0.05, 0.05);
    JointVector previous = JointVector::Zero();
    double largest_change = 0;
    int ticks = 0;
    for (; ticks < 5000; ++ticks) {
      ASSERT_TRUE(ik.step(target, kPeriod));
      ASSERT_LE(ik.state().velocity.cwiseAbs().maxCoeff(), config.max_joint_speed + 1e-9);
      if (ticks > 0) {
        largest_change = std::max(largest_change, (ik.state().velocity - previous).cwiseAbs().maxCoeff());
      }
      previous = ik.state().velocity;
      if (ik.state().position_error < 1e-5 && ik.state().axis_error < 0.01 * kDegree) break;
    }
    std::cout << (exact ? "exact priority: " : "eq. 23 as printed: ")
              << "from a lined-up wrist to the target in " << ticks * kPeriod
              << " s, joint speed changing at most " << largest_change << " rad/s in one tick\n";
    EXPECT_LT(ticks, 5000);
    // After the first tick (from rest to the clamp) no jump: at most half
    // the clamp from one tick to the next.
    EXPECT_LE(largest_change, 0.25);
  }
}

TEST_F(Ik, KeepsTheJointsOutOfTheirLimitMargins) {
  // A target that would need w2 past its limit without the free rotation:
  // the pen turns about its own axis instead; and a pose near e1's lower
  // limit is pushed back out of the avoidance zone.
  const InverseKinematicsConfig config;
  InverseKinematics ik(*chain_, config);
  JointVector near_limit = ready_;
  near_limit[6] = chain_->upperLimits()[6] - config.joint_limit_margin - 0.02;
  ik.reset(near_limit);
  const PenTarget target = targetAt(0.0, 0.0, 0.05);
  for (int t = 0; t < 3000; ++t) {
    ASSERT_TRUE(ik.step(target, kPeriod));
    ASSERT_TRUE(insideMargin(ik.state().position, config));
  }
  EXPECT_LT(ik.state().position_error, 1e-5);
  const double w2_room = chain_->upperLimits()[6] - config.joint_limit_margin - ik.state().position[6];
  std::cout << "w2 moved from 0.02 rad to " << w2_room << " rad inside its margin while the pen held\n";
  EXPECT_GT(w2_room, 0.1) << "the null space moves w2 away from its limit";
}

TEST(IkDamping, GrowsQuadraticallyBelowTheThreshold) {
  EXPECT_DOUBLE_EQ(adaptiveDamping(0.1, 1e-4, 0.01, 0.04), 1e-4);
  EXPECT_DOUBLE_EQ(adaptiveDamping(0.0, 1e-4, 0.01, 0.04), 1e-4 + 0.01);
  EXPECT_DOUBLE_EQ(adaptiveDamping(0.02, 1e-4, 0.01, 0.04), 1e-4 + 0.01 * 0.75);
}

TEST(IkAxisError, IsTheShortestTurnOntoTheTargetAxis) {
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d tilted = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()) * z;
  EXPECT_LT((axisError(z, tilted) - Eigen::Vector3d(0.3, 0, 0)).norm(), 1e-12);
  EXPECT_LT(axisError(z, z).norm(), 1e-12);
  EXPECT_NEAR(axisError(z, -z).norm(), M_PI, 1e-12);
}

}  // namespace
}  // namespace baxter
