// The pen's figures in metrics.json on logs built by hand: the force in band
// from the truth and from the estimate, the estimate's error, the longest
// time above the force limit, and how often and how long the pen left the
// paper after each stroke's first touch.
#include <gtest/gtest.h>

#include <cmath>

#include "report/drawing_metrics.h"
#include "scenario/scenario.h"

namespace baxter {
namespace {

constexpr double kPeriod = 0.002;  // s, the 500 Hz control tick

// Appends `ticks` ticks to the log, one period apart.
void addTicks(SessionResult& result, int ticks, bool drawing, int stroke, double true_force,
              double estimate) {
  for (int i = 0; i < ticks; ++i) {
    SessionTick tick;
    tick.time = result.log.empty() ? 0.0 : result.log.back().time + kPeriod;
    tick.drawing = drawing;
    tick.stroke = stroke;
    tick.true_force = true_force;
    tick.normal_force = estimate;
    tick.contact = true_force > 0.0;  // the session's contact in the twin
    result.log.push_back(tick);
  }
}

// Two strokes, the estimate a steady 4 N wherever the pen is down:
// - stroke 0: 5 ticks coming down (no true force), then 95 ticks whose true
//   force is 4 N but for two lift-offs of 10 and 5 ticks (0 N);
// - 10 ticks with the pen up between the strokes;
// - stroke 1: 50 ticks in contact, 4 N but for 15 ticks at 25 N and, after
//   5 ticks at 4 N, 5 ticks at 22 N.
SessionResult aHoppingDrawing() {
  SessionResult result;
  result.completed = true;
  addTicks(result, 5, true, 0, 0.0, 4.0);
  addTicks(result, 25, true, 0, 4.0, 4.0);
  addTicks(result, 10, true, 0, 0.0, 4.0);  // lift-off 1
  addTicks(result, 20, true, 0, 4.0, 4.0);
  addTicks(result, 5, true, 0, 0.0, 4.0);  // lift-off 2
  addTicks(result, 35, true, 0, 4.0, 4.0);
  addTicks(result, 10, false, 0, 0.0, 0.0);
  addTicks(result, 20, true, 1, 4.0, 4.0);
  addTicks(result, 15, true, 1, 25.0, 4.0);
  addTicks(result, 5, true, 1, 4.0, 4.0);
  addTicks(result, 5, true, 1, 22.0, 4.0);
  addTicks(result, 5, true, 1, 4.0, 4.0);
  return result;
}

nlohmann::json metricsOf(const SessionResult& result, const std::string& yaml, bool truth) {
  const Scenario scenario = loadScenarioText(yaml, "test_scenario", ".");
  RunContext context;
  context.scenario = &scenario;
  context.have_truth = truth;
  return drawingMetrics(result, context);
}

double number(const nlohmann::json& m, const char* key) {
  EXPECT_TRUE(m.contains(key) && m[key].is_number()) << key;
  return m.value(key, std::nan(""));
}

const char* const kVelocity = "name: x\ncontroller: {type: velocity}\n";  // band [3.5, 5] N, limit 20 N

TEST(PenMetrics, LiftOffsAndTimeOffThePaperAfterEachFirstTouch) {
  const nlohmann::json m = metricsOf(aHoppingDrawing(), kVelocity, true);
  // 95 + 50 pen-down ticks after the first touches, 15 of them off the
  // paper; the pen coming down and the lift at the stroke's end count not.
  EXPECT_EQ(m["pen_lift_offs"].get<int>(), 2);
  EXPECT_NEAR(number(m, "pen_off_paper_fraction"), 15.0 / 145, 1e-12);
  EXPECT_NEAR(number(m, "pen_lift_offs_per_s"), 2 / (145 * kPeriod), 1e-9);
}

TEST(PenMetrics, TheEstimatesErrorAgainstTheTruth) {
  const nlohmann::json m = metricsOf(aHoppingDrawing(), kVelocity, true);
  // Off by 4 N for 15 ticks, 21 N for 15 and 18 N for 5, of 145.
  EXPECT_NEAR(number(m, "pen_force_estimate_rms_error_n"),
              std::sqrt((15 * 16.0 + 15 * 441.0 + 5 * 324.0) / 145), 1e-12);
}

TEST(PenMetrics, TheForceInBandFromTheTruthAndFromTheEstimate) {
  const nlohmann::json twin = metricsOf(aHoppingDrawing(), kVelocity, true);
  // The truth: out of [3.5, 5] N for 15 ticks at 0 N and 20 above; the
  // estimate, 4 N from the first tick of each stroke, always in it.
  EXPECT_NEAR(number(twin, "pen_force_in_band_fraction_truth"), 110.0 / 145, 1e-12);
  EXPECT_NEAR(number(twin, "pen_force_in_band_fraction_estimate"), 1.0, 1e-12);
  EXPECT_EQ(twin["pen_force_in_band_fraction"], twin["pen_force_in_band_fraction_truth"]);

  // On the robot the old key is the estimate's and the truth's figures are
  // not written.
  const nlohmann::json robot = metricsOf(aHoppingDrawing(), kVelocity, false);
  EXPECT_NEAR(number(robot, "pen_force_in_band_fraction"), 1.0, 1e-12);
  EXPECT_NEAR(number(robot, "pen_force_in_band_fraction_estimate"), 1.0, 1e-12);
  EXPECT_FALSE(robot.contains("pen_force_in_band_fraction_truth"));
  EXPECT_FALSE(robot.contains("pen_force_estimate_rms_error_n"));
}

TEST(PenMetrics, TheLongestTimeAboveTheControllersForceLimit) {
  // 15 ticks above the 20 N limit at once (the 5 at 22 N are a shorter run).
  EXPECT_NEAR(number(metricsOf(aHoppingDrawing(), kVelocity, true), "longest_over_force_limit_s"),
              15 * kPeriod, 1e-12);
  // A limit of 23 N: still the 15 at 25 N; of 30 N: never above.
  const std::string limit = "name: x\ncontroller: {type: velocity, safety: {pen_force_limit: ";
  EXPECT_NEAR(number(metricsOf(aHoppingDrawing(), limit + "23}}\n", true), "longest_over_force_limit_s"),
              15 * kPeriod, 1e-12);
  EXPECT_EQ(number(metricsOf(aHoppingDrawing(), limit + "30}}\n", true), "longest_over_force_limit_s"), 0.0);
  // On the robot the estimate is judged, a steady 4 N.
  EXPECT_EQ(number(metricsOf(aHoppingDrawing(), kVelocity, false), "longest_over_force_limit_s"), 0.0);
}

TEST(PenMetrics, OnTheRobotTheContactIsTheSessions) {
  // Without the truth the session marks contact from the estimate: here
  // the log says the pen never left the paper.
  SessionResult result = aHoppingDrawing();
  for (SessionTick& tick : result.log) {
    tick.true_force = 0.0;
    tick.contact = tick.drawing;
  }
  const nlohmann::json m = metricsOf(result, kVelocity, false);
  EXPECT_EQ(m["pen_lift_offs"].get<int>(), 0);
  EXPECT_EQ(number(m, "pen_off_paper_fraction"), 0.0);
  EXPECT_EQ(number(m, "pen_lift_offs_per_s"), 0.0);
}

TEST(PenMetrics, ALogWithoutContactGivesNoLiftOffs) {
  SessionResult result;
  addTicks(result, 20, true, 0, 0.0, 0.0);
  const nlohmann::json m = metricsOf(result, kVelocity, true);
  EXPECT_EQ(m["pen_lift_offs"].get<int>(), 0);
  EXPECT_EQ(number(m, "pen_off_paper_fraction"), 0.0);
  EXPECT_EQ(number(m, "pen_lift_offs_per_s"), 0.0);
  EXPECT_TRUE(std::isnan(number(m, "pen_force_estimate_rms_error_n")));  // never touched
}

}  // namespace
}  // namespace baxter
