// Completing a drawing (session.completion): the hand camera's final
// picture compared with the plan, the missing stretches drawn again, judged
// by the twin's true ink.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>

#include "mujoco_twin.h"
#include "scenario/scenario.h"
#include "session/drawing_run.h"
#include "twin_motion.h"

namespace baxter {
namespace {

Scenario fixture(const char* name) {
  return loadScenario(std::string(BAXTER_SOURCE_DIR) + "/tests/fixtures/scenarios/" + name + ".yaml");
}

DrawingRunResult draw(const Scenario& scenario) { return test::drawInTwin(scenario); }
double number(const DrawingRunResult& run, const char* key) { return test::metric(run, key); }

// m from p to the nearest point of the paths.
double distanceTo(const SheetPolylines& paths, const Eigen::Vector2d& p) {
  double nearest = 1e9;
  for (const auto& path : paths) {
    for (size_t i = 1; i < path.size(); ++i) {
      const Eigen::Vector2d a = path[i - 1], ab = path[i] - a;
      const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
      nearest = std::min(nearest, (a + t * ab - p).norm());
    }
  }
  return nearest;
}

// The strokes the log drew: the drawing's, then the completion's after them.
int highestStroke(const SessionResult& session) {
  int highest = -1;
  for (const SessionTick& tick : session.log) highest = std::max(highest, tick.stroke);
  return highest;
}

// A sheet believed 20-30 mm above the paper (from the scenario's seed) and
// no hold on the strokes' first points: the impedance controller finds the
// paper some way into each stroke, and the completion draws what it left
// out on the paper where the pen found it, in one pass.
TEST(StrokeCompletion, TheStretchesLostToASheetBelievedHighAreDrawnOnThePaperThePenFound) {
  Scenario scenario = fixture("house_believed_high");
  std::mt19937_64 random(scenario.twin.seed);
  const double high_mm = std::uniform_real_distribution<double>(20.0, 30.0)(random);
  scenario.sheet_estimate.believed_offset_mm = Eigen::Vector3d(0, 0, -high_mm);
  SCOPED_TRACE("the sheet believed " + std::to_string(high_mm) + " mm high");
  const DrawingRunResult run = draw(scenario);
  ASSERT_TRUE(run.session.completed) << run.session.stop_reason;

  const double before = number(run, "first_pass_truth_coverage");
  EXPECT_LT(before, 0.97) << "the premise: the first pass leaves stretches out";
  EXPECT_GT(number(run, "truth_coverage"), 0.99);
  EXPECT_LT(number(run, "truth_spurious_ink"), 0.02) << "no ink off the lines";
  EXPECT_EQ(number(run, "completion_remaining_stretches"), 0.0);
  EXPECT_EQ(number(run, "completion_passes"), 1.0);
  // The paper found 20-30 mm below the estimate (with the camera's own
  // 0.3 mm above the paper).
  EXPECT_NEAR(number(run, "completion_paper_offset_mm"), high_mm, 1.0);

  ASSERT_GE(run.session.completion.size(), 2u) << "a pass that drew, and a look that found nothing missing";
  const CompletionPass& first = run.session.completion[0];
  EXPECT_TRUE(first.drawn);
  ASSERT_FALSE(first.stretches.empty());
  // What the camera found missing is what the truth did.
  double missing_mm = 0.0;
  for (const MissingStretch& stretch : first.stretches) missing_mm += stretch.missing_mm;
  const double expected_mm = run.plan.figures.pen_down_length * 1000;
  EXPECT_NEAR(missing_mm / expected_mm, 1.0 - before, 0.03);
  EXPECT_FALSE(run.session.completion[1].drawn);
  EXPECT_TRUE(run.session.completion[1].stretches.empty());
  // The completion's strokes come after the drawing's in the log.
  EXPECT_EQ(highestStroke(run.session),
            static_cast<int>(run.plan.strokes.size()) + static_cast<int>(first.stretches.size()) - 1);
}

// The position controller at 0.1 m/s rounds its corners and skips: the
// completion draws every stretch the camera finds without ink on it until
// it finds none, in at most two passes. The ink that went astray stays
// (it cannot be taken off) and the truth's coverage, measured to the
// centre line of the ink, keeps some of it.
TEST(StrokeCompletion, TheFastHouseIsDrawnUntilTheCameraFindsNothingMissing) {
  const Scenario scenario = fixture("house_fast_position");
  const DrawingRunResult run = draw(scenario);
  ASSERT_TRUE(run.session.completed) << run.session.stop_reason;
  const double before = number(run, "first_pass_truth_coverage");
  EXPECT_LT(before, 0.9) << "the premise";
  EXPECT_GT(number(run, "truth_coverage"), 0.96);
  EXPECT_GT(number(run, "truth_coverage") - before, 0.08);
  EXPECT_LT(number(run, "first_pass_coverage"), 0.9) << "the camera saw what the truth has";
  EXPECT_EQ(number(run, "completion_remaining_stretches"), 0.0);
  EXPECT_GE(number(run, "completion_passes"), 1.0);
  EXPECT_LE(number(run, "completion_passes"), 2.0);
  EXPECT_GT(number(run, "completion_length_mm"), 50.0);
  EXPECT_TRUE(run.violations.empty()) << run.violations.front();
  // Each stretch drawn again lies on its stroke: the measured pen path of
  // the completion's strokes stays within the coverage's 1.5 mm of the expected drawing
  // (1.4 mm at this seed, in a corner).
  const size_t drawing_strokes = run.plan.strokes.size();
  ASSERT_GT(run.session.planned_paths.size(), drawing_strokes);
  double farthest = 0.0;
  for (size_t k = drawing_strokes; k < run.session.planned_paths.size(); ++k) {
    for (const Eigen::Vector2d& p : run.session.planned_paths[k])
      farthest = std::max(farthest, distanceTo(run.session.expected_paths, p));
  }
  EXPECT_LT(farthest, 0.0015);
}

// With nothing to complete, the completion looks once and draws nothing:
// the drawing's time and figures are the drawing's alone.
TEST(StrokeCompletion, ADrawingWithNothingMissingIsLookedAtOnceAndLeftAsItIs) {
  Scenario scenario = fixture("house_believed_high");
  scenario.sheet_estimate.believed_offset_mm.setZero();
  scenario.planning.landing_timeout = Scenario{}.planning.landing_timeout;
  const DrawingRunResult run = draw(scenario);
  ASSERT_TRUE(run.session.completed) << run.session.stop_reason;
  ASSERT_EQ(run.session.completion.size(), 1u);
  EXPECT_FALSE(run.session.completion[0].drawn);
  EXPECT_EQ(number(run, "completion_passes"), 0.0);
  EXPECT_EQ(number(run, "completion_time_s"), 0.0);
  EXPECT_EQ(highestStroke(run.session), static_cast<int>(run.plan.strokes.size()) - 1);
  EXPECT_DOUBLE_EQ(number(run, "first_pass_truth_coverage"), number(run, "truth_coverage"));
}

}  // namespace
}  // namespace baxter
