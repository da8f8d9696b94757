// The sheet's pose by camera, by touch, by both, or given
// (session.sheet_estimate), each judged against the twin's truth.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <random>
#include <string>

#include "mujoco_twin.h"
#include "scenario/scenario.h"
#include "session/drawing_run.h"
#include "twin_motion.h"

namespace baxter {
namespace {

// The thesis's circle mark, a short drawing, with the default estimate (the
// thesis's scenarios keep the thesis's visual one).
Scenario circleMark(const char* controller) {
  Scenario scenario =
      loadScenario(std::string(BAXTER_SOURCE_DIR) + "/scenarios/thesis/circle_mark_" + controller + ".yaml");
  scenario.sheet_estimate.method = SheetEstimateChoice{}.method;
  return scenario;
}

DrawingRunResult draw(const Scenario& scenario) { return test::drawInTwin(scenario); }
double number(const DrawingRunResult& run, const char* key) { return test::metric(run, key); }

// A sheet believed 20-30 mm above the paper (drawn from the scenario's
// seed): the position controller, which has no force to find the paper
// with, draws in the air from the camera's estimate alone, and draws the
// whole circle on the touched sheet.
TEST(SheetEstimate, TheTouchFindsASheetBelievedCentimetresHighWhereTheCameraAloneDrawsInTheAir) {
  Scenario scenario = circleMark("position");
  std::mt19937_64 random(scenario.twin.seed);
  const double high_mm = std::uniform_real_distribution<double>(20.0, 30.0)(random);
  scenario.sheet_estimate.believed_offset_mm = Eigen::Vector3d(0, 0, -high_mm);
  SCOPED_TRACE("the sheet believed " + std::to_string(high_mm) + " mm high");

  scenario.sheet_estimate.method = SheetEstimateMethod::kVisual;
  const DrawingRunResult alone = draw(scenario);
  EXPECT_EQ(alone.metrics.value("sheet_estimate", std::string()), "visual");
  EXPECT_NEAR(number(alone, "plane_height_offset_mm"), -high_mm, 1.0) << "above the paper";
  EXPECT_LT(number(alone, "truth_coverage"), 0.1);
  EXPECT_FALSE(alone.metrics.contains("touch_contacts_mm"));

  scenario.sheet_estimate.method = SheetEstimateMethod::kVisualThenTouch;
  const DrawingRunResult touched = draw(scenario);
  ASSERT_TRUE(touched.session.completed) << touched.session.stop_reason;
  EXPECT_EQ(touched.metrics.value("sheet_estimate", std::string()), "visual_then_touch");
  EXPECT_EQ(touched.metrics.value("touch_points", std::string()), "drawing");
  EXPECT_NEAR(number(touched, "before_touch_plane_height_offset_mm"), -high_mm, 1.0);
  // The pen's indentation taken out: the touched plane is the paper's surface.
  EXPECT_LT(number(touched, "plane_height_error_mm"), 0.4);
  EXPECT_LT(number(touched, "plane_normal_error_deg"), 0.2);
  EXPECT_GT(number(touched, "truth_coverage"), 0.95);
  EXPECT_GT(number(touched, "touch_time_s"), 5.0);
  // Each contact lies on the drawing's circle, where the estimate put it.
  const Eigen::Isometry3d truth = MujocoTwin(scenario.twin).trueSheetPose();
  for (const Eigen::Vector3d& contact : touched.session.touch_contacts) {
    const Eigen::Vector3d on_sheet = truth.inverse() * contact;
    EXPECT_LT(std::abs(on_sheet.z()), 0.0005);
    double nearest = 1e9;
    for (const PenSample& sample : touched.plan.trajectory.samples)
      if (sample.drawing)
        nearest = std::min(nearest, (sample.position.head<2>() - on_sheet.head<2>()).norm());
    EXPECT_LT(nearest, 0.002) << "a touch off the drawing's strokes";
  }
  for (const double force : touched.session.touch_forces) EXPECT_GT(force, 2.0);
}

// A camera mounted 4/-3/6 mm and 1.5/-1/0.8 degrees off its believed place:
// the camera's sheet is 7 mm high and tilted 1.7 degrees; touched, its
// plane is right. Where it lies in the plane stays the camera's (only a
// hand-eye calibration corrects that).
TEST(SheetEstimate, TheTouchedPlaneCorrectsTheHeightAndTiltOfACameraMountedOff) {
  Scenario scenario = circleMark("impedance");
  scenario.twin.perturbations.camera_offset_mm = Eigen::Vector3d(4, -3, 6);
  scenario.twin.perturbations.camera_rotation_deg = Eigen::Vector3d(1.5, -1, 0.8);
  const DrawingRunResult run = draw(scenario);
  EXPECT_GT(number(run, "before_touch_plane_height_error_mm"), 4.0);
  EXPECT_GT(number(run, "before_touch_plane_normal_error_deg"), 1.0);
  EXPECT_LT(number(run, "plane_height_error_mm"), 0.4);
  EXPECT_LT(number(run, "plane_normal_error_deg"), 0.2);
  EXPECT_NEAR(number(run, "plane_yaw_error_deg"), number(run, "before_touch_plane_yaw_error_deg"), 0.1);
}

// touch: the thesis's haptic estimate, the whole frame from the three
// touched dots.
TEST(SheetEstimate, TouchAloneTakesTheFrameFromTheThreeDots) {
  Scenario scenario = circleMark("impedance");
  scenario.sheet_estimate.method = SheetEstimateMethod::kTouch;
  const DrawingRunResult run = draw(scenario);
  ASSERT_TRUE(run.session.completed) << run.session.stop_reason;
  EXPECT_EQ(run.metrics.value("touch_points", std::string()), "dots");
  const std::array<Eigen::Vector3d, 4> dots = scenario.twin.scene.sheet.dotCenters();
  const Eigen::Isometry3d truth = MujocoTwin(scenario.twin).trueSheetPose();
  const std::array<Eigen::Vector3d, 3> touched_dots = {truth * dots[0], truth * dots[1], truth * dots[3]};
  for (int i = 0; i < 3; ++i)
    EXPECT_LT((run.session.touch_contacts[i] - touched_dots[i]).norm(), 0.003) << "dot " << i;
  EXPECT_LT(number(run, "plane_position_error_mm"), 2.0);
  EXPECT_LT(number(run, "plane_height_error_mm"), 0.4);
  EXPECT_LT(number(run, "plane_yaw_error_deg"), 0.5);
}

// given: a pose measured by hand; the camera takes only the pictures.
TEST(SheetEstimate, AGivenPoseIsUsedAsItIsAndTheCameraOnlyJudges) {
  Scenario scenario = circleMark("impedance");
  const Eigen::Isometry3d truth = MujocoTwin(scenario.twin).trueSheetPose();
  scenario.sheet_estimate.method = SheetEstimateMethod::kGiven;
  // 2 mm off the truth along x, as a hand measurement might be.
  scenario.sheet_estimate.given_position_mm = truth.translation() * 1000 + Eigen::Vector3d(2, 0, 0);
  scenario.sheet_estimate.given_rpy_deg = truth.linear().eulerAngles(2, 1, 0).reverse() * 180 / M_PI;
  EXPECT_TRUE(scenario.sheet_estimate.givenPose().linear().isApprox(truth.linear(), 1e-9));
  const DrawingRunResult run = draw(scenario);
  ASSERT_TRUE(run.session.completed) << run.session.stop_reason;
  EXPECT_EQ(run.metrics.value("sheet_estimate", std::string()), "given");
  EXPECT_EQ(run.session.sheet.frames, 0) << "the camera estimated nothing";
  EXPECT_NEAR(number(run, "plane_position_error_mm"), 2.0, 1e-6);
  EXPECT_FALSE(run.session.camera_before.image.empty());
  // The drawing lands 2 mm off, where the given pose put it, and the
  // camera's final picture sees it there as the truth does.
  EXPECT_GT(number(run, "truth_chamfer_mm"), 1.0);
  EXPECT_LT(number(run, "truth_chamfer_mm"), 3.0);
  EXPECT_NEAR(number(run, "chamfer_mm"), number(run, "truth_chamfer_mm"), 0.5);
}

// A sheet believed 15 cm high: the pen finds no paper within max_depth,
// the run fails before drawing with the right arm back at the initial pose.
TEST(SheetEstimate, NoPaperUnderATouchIsAFailureBeforeAnyDrawing) {
  Scenario scenario = circleMark("impedance");
  scenario.sheet_estimate.believed_offset_mm = Eigen::Vector3d(0, 0, -150);
  scenario.sheet_estimate.touch.timeout = 5.0;
  MujocoTwin twin(scenario.twin);
  const DrawingRunResult run = runDrawing(scenario, planScenario(scenario), test::twinSetup(twin, twin));
  EXPECT_FALSE(run.session.completed);
  EXPECT_EQ(run.session.failure, SessionFailure::kSheetNotTouched);
  EXPECT_EQ(failureOf(run.session, run.violations), "sheet_not_touched");
  EXPECT_NE(run.session.stop_reason.find("the sheet could not be touched"), std::string::npos)
      << run.session.stop_reason;
  EXPECT_NE(run.session.stop_reason.find("first touch point"), std::string::npos) << run.session.stop_reason;
  EXPECT_TRUE(run.session.log.empty()) << "nothing was drawn";
  EXPECT_EQ(cv::countNonZero(twin.inkImage()), 0) << "the pen never reached the paper";
  RobotState state;
  twin.read(state);
  const JointVector initial = twin.scene().poses().get(scenario.initial_pose).right;
  EXPECT_LT((state.right.position - initial).cwiseAbs().maxCoeff(), 0.02);
}

TEST(SheetEstimate, TheScenarioRefusesAGivenMethodWithoutAPoseAndAPositionControllerToTouch) {
  auto errorOf = [](const std::string& text) {
    try {
      loadScenarioText(text, "inline.yaml", ".");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(errorOf("session:\n  sheet_estimate:\n    method: given\n")
                .find("session.sheet_estimate.given_position_mm: method given needs"),
            std::string::npos);
  EXPECT_NE(errorOf("session:\n  sheet_estimate:\n    touch_controller: position\n")
                .find("session.sheet_estimate.touch_controller: 'position' is not one of velocity, torque, "
                      "impedance"),
            std::string::npos);
  EXPECT_NE(errorOf("session:\n  sheet_estimate:\n    method: feel\n")
                .find("'feel' is not one of visual, touch, visual_then_touch, given"),
            std::string::npos);
  const Scenario fine = loadScenarioText(
      "session:\n  sheet_estimate:\n    believed_offset_mm: [0, 0, -30]\n    touch:\n"
      "      indentation_mm: 1.1\n",
      "inline.yaml", ".");
  EXPECT_EQ(fine.sheet_estimate.method, SheetEstimateMethod::kVisualThenTouch);
  EXPECT_DOUBLE_EQ(fine.sheet_estimate.touch.indentation, 0.0011);
  EXPECT_DOUBLE_EQ(fine.sheet_estimate.believed_offset_mm.z(), -30.0);
}

}  // namespace
}  // namespace baxter
