// The sheet search (session/sheet_search.h): when the initial pose does not
// show the four dots, the left arm moves the hand camera and looks again.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "mujoco_twin.h"
#include "report/drawing_report.h"
#include "scenario/scenario.h"
#include "session/drawing_run.h"
#include "session/sheet_search.h"
#include "twin_motion.h"

namespace baxter {
namespace {

TEST(SheetSearchMoves, BackAwayFirstThenTiltEachPlaceOnceAndNoMoreThanAsked) {
  const SheetSearchConfig config;
  const std::vector<Eigen::Isometry3d> moves = sheetSearchMoves(config);
  ASSERT_EQ(moves.size(), 19u);
  // Backed away along the optical axis (-z), without a tilt, 1, 2, 3 steps.
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(moves[i].translation().isApprox(Eigen::Vector3d(0, 0, -(i + 1) * config.back_away)));
    EXPECT_TRUE(moves[i].linear().isIdentity(1e-12));
  }
  // Then each tilt by the configured angle about x or y, the optical axis
  // turned by it.
  for (size_t i = 3; i < moves.size(); ++i) {
    const double turn = std::acos(moves[i].linear().col(2).dot(Eigen::Vector3d::UnitZ()));
    EXPECT_NEAR(turn, config.tilt, 1e-9) << i;
    EXPECT_NEAR(moves[i].linear().col(2).z(), std::cos(config.tilt), 1e-9);
  }
  for (size_t i = 0; i < moves.size(); ++i) {
    EXPECT_FALSE(moves[i].isApprox(Eigen::Isometry3d::Identity(), 1e-9)) << i;
    for (size_t j = 0; j < i; ++j) EXPECT_FALSE(moves[i].isApprox(moves[j], 1e-9)) << i << " " << j;
  }
  SheetSearchConfig few = config;
  few.places = 5;
  EXPECT_EQ(sheetSearchMoves(few).size(), 5u);
  few.places = 0;
  EXPECT_TRUE(sheetSearchMoves(few).empty());
  SheetSearchConfig tilt_only = config;
  tilt_only.back_away = 0;
  EXPECT_EQ(sheetSearchMoves(tilt_only).size(), 4u);
  tilt_only.tilt = 0;
  EXPECT_TRUE(sheetSearchMoves(tilt_only).empty());
}

struct Found {
  bool found = false;
  std::string message;
  double position_error_mm = 0;  // of the estimate against the twin's true sheet
  SessionResult result;
  double left_arm_off_initial = 0;  // rad, largest joint, after the search
};

// The twin with the camera mounted `along` mm off its believed place along
// its optical axis; the session's steps 2-3.
Found findTheSheet(double along_mm, int places) {
  Scenario scenario = loadScenario(std::string(BAXTER_SOURCE_DIR) + "/scenarios/default.yaml");
  scenario.twin.perturbations.camera_offset_mm = Eigen::Vector3d(0, 0, along_mm);
  scenario.sheet_search.places = places;
  MujocoTwin twin(scenario.twin);
  const RobotModel& model = twin.scene().robot();
  const SessionConfig config = sessionConfig(scenario, twin.scene().poses());
  DrawingSession session(twin, model, config, &twin);
  Found f;
  try {
    const SheetEstimate estimate = session.findSheet(f.result);
    f.found = true;
    f.position_error_mm = (estimate.rMo.translation() - twin.trueSheetPose().translation()).norm() * 1000;
  } catch (const SheetNotFound& not_found) {
    f.message = not_found.what();
  }
  RobotState state;
  twin.read(state);
  f.left_arm_off_initial = (state.left.position - config.initial_pose.left).cwiseAbs().maxCoeff();
  return f;
}

// Without the search, a camera 30 mm behind its believed place sees the
// sheet's far half hidden by the hand and gives up; with it, every mount
// error from -30 to +40 mm along the axis finds the sheet, and the left
// arm is back where it started.
TEST(SheetSearch, ACameraMountedOffAlongItsAxisFindsTheSheetFromMinus30ToPlus40Mm) {
  const Found alone = findTheSheet(-30, 0);
  EXPECT_FALSE(alone.found);
  EXPECT_NE(alone.message.find("dots were not found"), std::string::npos) << alone.message;
  EXPECT_TRUE(alone.result.sheet_search.empty());

  for (const double along : {-30.0, -20.0, -10.0, 0.0, 10.0, 20.0, 30.0, 40.0}) {
    SCOPED_TRACE("camera " + std::to_string(along) + " mm along its axis");
    const Found f = findTheSheet(along, SheetSearchConfig{}.places);
    ASSERT_TRUE(f.found) << f.message;
    // The estimate is off by the mount error (nothing here corrects it),
    // not more.
    EXPECT_LT(f.position_error_mm, std::abs(along) + 3.0);
    EXPECT_LT(f.left_arm_off_initial, 0.01);
    if (along == -30.0) {
      // Searched: the initial pose first, not found; the last place found.
      ASSERT_GE(f.result.sheet_search.size(), 2u);
      EXPECT_FALSE(f.result.sheet_search.front().found);
      EXPECT_TRUE(f.result.sheet_search.front().move.isApprox(Eigen::Isometry3d::Identity()));
      EXPECT_TRUE(f.result.sheet_search.back().found);
      for (size_t i = 1; i + 1 < f.result.sheet_search.size(); ++i)
        EXPECT_FALSE(f.result.sheet_search[i].found) << i;
      // The report's picture of the places: four to a row, each half size.
      const cv::Mat picture = sheetSearchPicture(f.result.sheet_search);
      const cv::Mat tile = dotSearchPicture(f.result.sheet_search.front().seen, false);
      ASSERT_FALSE(tile.empty());
      EXPECT_EQ(picture.cols, 4 * (tile.cols / 2));
      const int rows = static_cast<int>((f.result.sheet_search.size() + 3) / 4);
      EXPECT_EQ(picture.rows, rows * (tile.rows / 2 + 20));
    } else if (along == 0.0) {
      EXPECT_TRUE(f.result.sheet_search.empty()) << "found from the initial pose";
    }
  }
}

// The close final picture from a camera 30 mm behind its believed place
// does not show the four dots either (the hand covers them): the search's
// moves from the close pose find a picture that does, and the drawing is
// judged from it.
TEST(SheetSearch, TheCloseFinalPictureIsSearchedForTooWhenItsPoseDoesNotShowTheDots) {
  Scenario scenario =
      loadScenario(std::string(BAXTER_SOURCE_DIR) + "/scenarios/thesis/circle_mark_impedance.yaml");
  scenario.twin.perturbations.camera_offset_mm = Eigen::Vector3d(0, 0, -30);
  // The camera's sheet, 30 mm off along its axis: the close pose over it
  // is where the hand covers the dots (the touched sheet would put the
  // camera elsewhere).
  scenario.sheet_estimate.method = SheetEstimateMethod::kVisual;
  MujocoTwin twin(scenario.twin);
  const DrawingRunResult run = runDrawing(scenario, planScenario(scenario), test::twinSetup(twin, twin));
  EXPECT_GE(run.metrics.value("sheet_search_places", 0), 1);
  EXPECT_EQ(run.metrics.value("final_picture_pose", std::string()), "close");
  EXPECT_GE(run.metrics.value("final_picture_search_place", 0), 1);
  EXPECT_EQ(run.session.camera_after.image.cols, 1280);
  // Judged from it: the dots were found in it.
  EXPECT_GT(run.metrics.value("final_picture_mm_per_px", 0.0), 0.0);
  EXPECT_FALSE(run.session.drawn.ink.empty());
}

}  // namespace
}  // namespace baxter
