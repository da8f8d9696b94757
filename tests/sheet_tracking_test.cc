// A sheet moved in its plane while the robot draws (the twin's
// perturbations.sheet_move_*), followed between strokes by the hand camera
// (session.sheet_tracking), judged by the twin's true ink.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "mujoco_twin.h"
#include "scenario/scenario.h"
#include "session/drawing_run.h"
#include "twin_motion.h"

namespace baxter {
namespace {

DrawingRunResult draw(const Scenario& scenario) { return test::drawInTwin(scenario); }
double number(const DrawingRunResult& run, const char* key) { return test::metric(run, key); }

// The robot time the first stroke ends at: the first pen-up tick after it.
double firstStrokeEnd(const SessionResult& session) {
  bool drew = false;
  for (const SessionTick& tick : session.log) {
    if (tick.drawing) drew = true;
    if (drew && !tick.drawing) return tick.time;
  }
  return std::nan("");
}

// The default smiley with its sheet moved after the face by up to 5 cm and
// 10 degrees (drawn from the scenario's seed): followed, the rest of the
// drawing lands on the face as it would on a sheet left alone; not
// followed, it lands centimetres off.
TEST(SheetTracking, ASheetMovedBetweenStrokesIsFollowedAndTheDrawingGoesOnInItsFrame) {
  Scenario scenario = loadScenario(std::string(BAXTER_SOURCE_DIR) + "/scenarios/default.yaml");
  scenario.sheet_tracking.between_strokes = true;
  const DrawingRunResult still = draw(scenario);
  ASSERT_TRUE(still.session.completed) << still.session.stop_reason;
  EXPECT_EQ(number(still, "sheet_moves_seen"), 0.0) << "the camera's noise is no move";
  EXPECT_GE(number(still, "sheet_track_pictures"), 3.0) << "before the smiley's first stroke and each after";
  EXPECT_EQ(number(still, "sheet_track_misses"), 0.0);

  std::mt19937_64 random(scenario.twin.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double distance_mm = 30.0 + 20.0 * unit(random), direction = 2 * M_PI * unit(random);
  const double turn_deg = (unit(random) < 0.5 ? -1 : 1) * (5.0 + 5.0 * unit(random));
  Perturbations& p = scenario.twin.perturbations;
  p.sheet_move_mm = {distance_mm * std::cos(direction), distance_mm * std::sin(direction)};
  p.sheet_move_deg = turn_deg;
  p.sheet_move_time_s = firstStrokeEnd(still.session) + 0.5;
  SCOPED_TRACE("the sheet moved by " + std::to_string(p.sheet_move_mm[0]) + ", " +
               std::to_string(p.sheet_move_mm[1]) + " mm and " + std::to_string(turn_deg) + " deg at " +
               std::to_string(p.sheet_move_time_s) + " s");

  const DrawingRunResult followed = draw(scenario);
  ASSERT_TRUE(followed.session.completed) << followed.session.stop_reason;
  ASSERT_EQ(number(followed, "sheet_moves_seen"), 1.0);
  const nlohmann::json& seen = followed.metrics["sheet_move_seen_mm"];
  EXPECT_NEAR(seen[0].get<double>(), p.sheet_move_mm[0], 1.0);
  EXPECT_NEAR(seen[1].get<double>(), p.sheet_move_mm[1], 1.0);
  EXPECT_NEAR(number(followed, "sheet_move_seen_deg"), turn_deg, 0.3);
  EXPECT_GT(number(followed, "sheet_move_seen_time_s"), p.sheet_move_time_s);
  // The goal: the true ink's chamfer within 0.5 mm of the sheet left alone.
  EXPECT_LT(std::abs(number(followed, "truth_chamfer_mm") - number(still, "truth_chamfer_mm")), 0.5);
  EXPECT_GT(number(followed, "truth_coverage"), 0.98);
  // The estimate the run ends with is the moved sheet's.
  EXPECT_LT(number(followed, "plane_position_error_mm"), 2.0);
  EXPECT_LT(number(followed, "plane_yaw_error_deg"), 0.3);
  // The planned picture follows the sheet too: the pen's path in the frame
  // the sheet had at each tick.
  EXPECT_LT(number(followed, "planned_chamfer_mm"), 1.0);

  scenario.sheet_tracking.between_strokes = false;
  const DrawingRunResult lost = draw(scenario);
  EXPECT_GT(number(lost, "truth_chamfer_mm"), number(still, "truth_chamfer_mm") + 2.0)
      << "not followed, the eyes and the mouth land off the face";
  EXPECT_EQ(number(lost, "sheet_moves_seen"), 0.0);
}

// The sheet moved after the camera estimated it and before the first
// stroke (while the pen touches it): the first look before the drawing is
// compared with the estimate's own view from the same pose, so the whole
// drawing follows the move; compared with nothing, it would all land off.
TEST(SheetTracking, ASheetMovedWhileItIsTouchedIsFollowedFromTheFirstStroke) {
  Scenario scenario = loadScenario(std::string(BAXTER_SOURCE_DIR) + "/scenarios/default.yaml");
  scenario.sheet_tracking.between_strokes = true;
  Perturbations& p = scenario.twin.perturbations;
  p.sheet_move_mm = {30.0, -20.0};
  p.sheet_move_deg = 8.0;
  p.sheet_move_time_s = 25.0;  // after the camera's estimate, before the first stroke
  const DrawingRunResult followed = draw(scenario);
  ASSERT_TRUE(followed.session.completed) << followed.session.stop_reason;
  ASSERT_GT(number(followed, "touch_time_s"), 0.0);
  ASSERT_EQ(number(followed, "sheet_moves_seen"), 1.0);
  EXPECT_NEAR(followed.metrics["sheet_move_seen_mm"][0].get<double>(), 30.0, 1.0);
  EXPECT_NEAR(followed.metrics["sheet_move_seen_mm"][1].get<double>(), -20.0, 1.0);
  EXPECT_NEAR(number(followed, "sheet_move_seen_deg"), 8.0, 0.3);
  EXPECT_GT(number(followed, "truth_coverage"), 0.98);
  EXPECT_LT(number(followed, "truth_chamfer_mm"), 1.0);
  EXPECT_LT(number(followed, "plane_position_error_mm"), 2.0);
}

}  // namespace
}  // namespace baxter
