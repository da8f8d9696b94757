// compare's score: its value on known figures, its worst for a drawing that
// cannot be measured, and the ranking it gives where the thesis's match
// value would give the other.
#include <gtest/gtest.h>

#include "report/compare_statistics.h"
#include "report/drawing_score.h"

namespace baxter {
namespace {

TEST(CompareScore, KnownFigures) {
  // 0.9 - 0.05 - 1 mm / 4 mm - (1 - 0.8) / 2
  EXPECT_NEAR(drawingScore({{"coverage", 0.9},
                            {"spurious_ink", 0.05},
                            {"chamfer_mm", 1.0},
                            {"pen_force_in_band_fraction", 0.8}}),
              0.9 - 0.05 - 0.25 - 0.1, 1e-12);
  // A perfect drawing, and a chamfer term capped at 1.
  EXPECT_DOUBLE_EQ(drawingScore({{"coverage", 1.0},
                                 {"spurious_ink", 0.0},
                                 {"chamfer_mm", 0.0},
                                 {"pen_force_in_band_fraction", 1.0}}),
                   kBestDrawingScore);
  EXPECT_NEAR(drawingScore({{"coverage", 0.2},
                            {"spurious_ink", 0.5},
                            {"chamfer_mm", 15.0},
                            {"pen_force_in_band_fraction", 0.4}}),
              0.2 - 0.5 - 1.0 - 0.3, 1e-12);
}

TEST(DrawingScore, InTheTwinTheTrueInkJudges) {
  const nlohmann::json camera_only = {
      {"coverage", 0.9}, {"spurious_ink", 0.0}, {"chamfer_mm", 0.0}, {"pen_force_in_band_fraction", 1.0}};
  nlohmann::json twin = camera_only;
  twin["truth_coverage"] = 0.5;
  twin["truth_spurious_ink"] = 0.1;
  twin["truth_chamfer_mm"] = 2.0;
  EXPECT_DOUBLE_EQ(drawingScore(camera_only), 0.9);
  EXPECT_DOUBLE_EQ(drawingScore(twin), 0.5 - 0.1 - 0.5);
}

TEST(CompareScore, AFigureThatCannotBeMeasuredCountsAsItsWorst) {
  // No picture: the drawn figures are null.
  EXPECT_DOUBLE_EQ(drawingScore({{"coverage", nullptr},
                                 {"spurious_ink", nullptr},
                                 {"chamfer_mm", nullptr},
                                 {"pen_force_in_band_fraction", 0.0}}),
                   kWorstDrawingScore);
  EXPECT_DOUBLE_EQ(drawingScore(nlohmann::json::object()), kWorstDrawingScore);
  EXPECT_NEAR(drawingScore({{"coverage", 0.5},
                            {"spurious_ink", 0.0},
                            {"chamfer_mm", std::nan("")},
                            {"pen_force_in_band_fraction", 1.0}}),
              0.5 - 1.0, 1e-12);
}

TEST(CompareScore, ABetterCoveredDrawingWithAWorseMatchRanksFirst) {
  // The torque controller's smiley matches far better (I1 0.4 against 9)
  // but covers half its lines; the velocity controller's covers them.
  const nlohmann::json velocity_run = {{"coverage", 0.96},
                                       {"spurious_ink", 0.02},
                                       {"chamfer_mm", 0.6},
                                       {"pen_force_in_band_fraction", 0.85},
                                       {"match_expected_drawn", 9.0}};
  const nlohmann::json torque_run = {{"coverage", 0.5},
                                     {"spurious_ink", 0.05},
                                     {"chamfer_mm", 1.5},
                                     {"pen_force_in_band_fraction", 0.9},
                                     {"match_expected_drawn", 0.4}};
  std::map<std::string, ScenarioStatistics> stats;
  for (int run = 0; run < 3; ++run) {
    stats["smiley_torque"].addRun(torque_run);
    stats["smiley_velocity"].addRun(velocity_run);
  }
  ASSERT_LT(stats["smiley_torque"]["match_expected_drawn"].mean(),
            stats["smiley_velocity"]["match_expected_drawn"].mean());
  EXPECT_EQ(stats["smiley_velocity"].score.values.size(), 3u);
  EXPECT_GT(stats["smiley_velocity"].score.mean(), stats["smiley_torque"].score.mean());

  const std::vector<std::string> names = {"smiley_torque", "smiley_velocity"};
  EXPECT_EQ(rankedByScore(names, stats), (std::vector<std::string>{"smiley_velocity", "smiley_torque"}));
  const std::map<std::string, std::string> controller_of = {{"smiley_torque", "torque"},
                                                            {"smiley_velocity", "velocity"}};
  const std::vector<ControllerScore> controllers = controllersByScore(names, controller_of, stats);
  ASSERT_EQ(controllers.size(), 2u);
  EXPECT_EQ(controllers[0].controller, "velocity");
  EXPECT_EQ(controllers[1].controller, "torque");
  EXPECT_EQ(controllers[0].score.values.size(), 3u);
  EXPECT_EQ(controllers[0].scenarios, 1);
}

TEST(CompareScore, AScenarioWithoutARunRanksLastAndTiesKeepTheirOrder) {
  std::map<std::string, ScenarioStatistics> stats;
  const nlohmann::json run = {
      {"coverage", 0.9}, {"spurious_ink", 0.0}, {"chamfer_mm", 1.0}, {"pen_force_in_band_fraction", 1.0}};
  stats["b"].addRun(run);
  stats["c"].addRun(run);
  EXPECT_EQ(rankedByScore({"a", "b", "c"}, stats), (std::vector<std::string>{"b", "c", "a"}));
  // Two drawings by one controller: all their runs count.
  stats["d"].addRun({{"coverage", 0.1}});
  const std::vector<ControllerScore> controllers =
      controllersByScore({"a", "b", "d"}, {{"a", "x"}, {"b", "y"}, {"d", "x"}}, stats);
  ASSERT_EQ(controllers.size(), 2u);
  EXPECT_EQ(controllers[0].controller, "y");
  EXPECT_EQ(controllers[1].controller, "x");
  EXPECT_EQ(controllers[1].scenarios, 2);
  EXPECT_EQ(controllers[1].score.values.size(), 1u);
}

}  // namespace
}  // namespace baxter
