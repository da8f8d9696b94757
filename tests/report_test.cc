// The report's figures: the one table of metrics against what metrics.json
// holds, the pen force band each controller is judged against, and the
// front view that follows the sheet's dots, the log's columns and the
// plots' column numbers taken from them.
#include <gtest/gtest.h>

#include <signal.h>

#include <cmath>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "control/force_band.h"
#include "evaluation/drawing_evaluation.h"
#include "model/model_files.h"
#include "report/compare_statistics.h"
#include "report/drawing_report.h"
#include "report/metric_table.h"
#include "report/plot_script.h"
#include "report/report_html.h"
#include "report/run_log.h"
#include "scenario/scenario.h"
#include "session/drawing_run.h"

namespace baxter {
namespace {

Scenario scenarioOf(const std::string& yaml) { return loadScenarioText(yaml, "test_scenario", "."); }

// A session result with every part the metrics read: a log of a drawing
// whose true force steps through 3.3, 4.0 and 4.9 N, and a final picture.
SessionResult aDrawnResult() {
  SessionResult result;
  result.completed = true;
  result.camera_after.image = cv::Mat(10, 10, CV_8UC3, cv::Scalar(255, 255, 255));
  result.expected_vs_drawn.coverage = 0.9;  // not blank
  result.drawn.ink = cv::Mat::zeros(10, 10, CV_8UC1);
  result.final_picture_pose = "close";
  result.final_picture_mm_per_px = 0.67;
  result.truth.ink = cv::Mat::zeros(10, 10, CV_8UC1);
  result.expected_vs_truth.coverage = 0.9;
  result.input.ink = cv::Mat::zeros(10, 10, CV_8UC1);
  for (double force : {3.3, 4.0, 4.9}) {
    SessionTick tick;
    tick.drawing = true;
    tick.stroke = 0;
    tick.true_force = tick.normal_force = force;
    result.log.push_back(tick);
  }
  return result;
}

nlohmann::json metricsOf(const SessionResult& result, const Scenario& scenario, bool truth = true) {
  RunContext context;
  context.scenario = &scenario;
  context.have_truth = truth;
  return drawingMetrics(result, context);
}

TEST(MetricTable, EveryKeyTheMetricsWriteIsInTheTable) {
  const Scenario scenario = scenarioOf("name: x\n");
  SessionResult stopped = aDrawnResult();
  stopped.completed = false;
  stopped.stop_reason = "a test";
  stopped.camera_after.image = cv::Mat();
  for (const SessionResult& result : {aDrawnResult(), stopped}) {
    for (bool truth : {true, false}) {
      const nlohmann::json metrics = metricsOf(result, scenario, truth);
      for (const auto& item : metrics.items())
        EXPECT_NE(findMetric(item.key()), nullptr) << item.key() << " is not in the metric table";
    }
  }
}

TEST(MetricTable, EveryBoundableMetricIsWritten) {
  const Scenario scenario = scenarioOf("name: x\n");
  const nlohmann::json metrics = metricsOf(aDrawnResult(), scenario);
  for (const std::string& name : boundableMetricNames()) {
    EXPECT_TRUE(metrics.contains(name)) << name << " may be bounded but is never written";
    EXPECT_TRUE(metrics[name].is_number()) << name;
  }
}

TEST(MetricTable, TheScenarioBoundsWhatTheTableMarksBoundable) {
  EXPECT_EQ(boundableMetrics(), boundableMetricNames());
  EXPECT_EQ(boundableMetricNames().front(), "match_expected_planned");
  std::set<std::string> names;
  for (const MetricInfo& metric : metricTable()) EXPECT_TRUE(names.insert(metric.name).second) << metric.name;
}

TEST(MetricTable, ATruthOnlyBoundDoesNotApplyWithoutTheTruth) {
  const Scenario scenario = scenarioOf("name: x\nbounds:\n  plane_position_error_mm: {max: 2}\n");
  ASSERT_TRUE(findMetric("plane_position_error_mm")->needs_truth);
  EXPECT_TRUE(boundViolations(metricsOf(aDrawnResult(), scenario, false), scenario).empty());
  const Scenario coverage = scenarioOf("name: x\nbounds:\n  coverage: {min: 0.5}\n");
  nlohmann::json metrics = metricsOf(aDrawnResult(), coverage, false);
  metrics.erase("coverage");
  ASSERT_EQ(boundViolations(metrics, coverage).size(), 1u);
  EXPECT_EQ(boundViolations(metrics, coverage)[0], "coverage is not available");
}

TEST(MetricTable, CompareTakesItsColumnsInTheTablesOrder) {
  std::vector<std::string> names;
  for (const MetricInfo* metric : comparedMetrics()) names.push_back(metric->name);
  EXPECT_EQ(names,
            (std::vector<std::string>{"match_expected_planned", "match_expected_drawn", "chamfer_mm",
                                      "coverage", "spurious_ink", "truth_stroke_coverage", "truth_breaks",
                                      "pen_force_in_band_fraction", "pen_force_estimate_rms_error_n",
                                      "pen_force_estimate_peak_error_n", "pen_lift_offs_per_s",
                                      "pen_off_paper_fraction", "max_pen_force_n", "drawing_time_s"}));
}

TEST(ForceBand, EachControllerIsJudgedAroundItsOwnForce) {
  ControllerConfig config;
  config.type = ControllerType::kVelocity;
  config.velocity.contact_force_min = 2.0;
  config.velocity.contact_force_max = 6.0;
  ForceBand band = penForceBand(config);
  EXPECT_DOUBLE_EQ(band.min, 2.0);
  EXPECT_DOUBLE_EQ(band.max, 6.0);
  EXPECT_TRUE(band.set_by_controller);

  EXPECT_DOUBLE_EQ(penForceTolerance(), 0.75);
  config.type = ControllerType::kImpedance;
  config.impedance.contact_force = 4.0;
  band = penForceBand(config);
  EXPECT_DOUBLE_EQ(band.min, 3.25);
  EXPECT_DOUBLE_EQ(band.max, 4.75);
  EXPECT_TRUE(band.set_by_controller);

  config.impedance.contact_force = 0.6;  // below the tolerance: the band starts at no force
  band = penForceBand(config);
  EXPECT_DOUBLE_EQ(band.min, 0.0);
  EXPECT_DOUBLE_EQ(band.max, 1.35);

  config.type = ControllerType::kJointTorque;
  config.joint_torque.pen_push_force = 6.0;
  band = penForceBand(config);
  EXPECT_DOUBLE_EQ(band.min, 5.25);
  EXPECT_DOUBLE_EQ(band.max, 6.75);

  // No force regulation: the velocity controller's default band, flagged.
  config.type = ControllerType::kPosition;
  band = penForceBand(config);
  EXPECT_DOUBLE_EQ(band.min, 3.5);
  EXPECT_DOUBLE_EQ(band.max, 5.0);
  EXPECT_FALSE(band.set_by_controller);
}

TEST(ForceBand, TheMetricsJudgeAnImpedanceRunAroundItsSetPoint) {
  // 3.3, 4.0, 4.9 N: two of three in the velocity band [3.5, 5], one in
  // the band of an impedance set-point of 3 N, [2.25, 3.75].
  const Scenario velocity = scenarioOf("name: v\ncontroller: {type: velocity}\n");
  const Scenario impedance =
      scenarioOf("name: i\ncontroller: {type: impedance, impedance: {contact_force: 3}}\n");
  const nlohmann::json v = metricsOf(aDrawnResult(), velocity);
  const nlohmann::json i = metricsOf(aDrawnResult(), impedance);
  EXPECT_EQ(v["pen_force_band_n"], nlohmann::json({3.5, 5.0}));
  EXPECT_NEAR(v["pen_force_in_band_fraction"].get<double>(), 2.0 / 3, 1e-12);
  EXPECT_EQ(i["pen_force_band_n"], nlohmann::json({2.25, 3.75}));
  EXPECT_NEAR(i["pen_force_in_band_fraction"].get<double>(), 1.0 / 3, 1e-12);
  EXPECT_TRUE(i["pen_force_band_set_by_controller"].get<bool>());
}

TEST(ForceBand, TheSessionKeepsItsContactDetectionWhateverTheController) {
  const JointPoses poses = JointPoses::load(defaultPosesPath());
  for (const char* type : {"velocity", "impedance", "torque", "position"}) {
    const Scenario s = scenarioOf(std::string("name: x\ncontroller:\n  type: ") + type +
                                  "\n  velocity: {contact_force_min: 3.0}\n");
    const SessionConfig config = sessionConfig(s, poses);
    EXPECT_DOUBLE_EQ(config.contact_detection_force, 1.5) << type;
    EXPECT_DOUBLE_EQ(config.pen_force_band.min, penForceBand(s.controller).min) << type;
    EXPECT_DOUBLE_EQ(config.pen_force_band.max, penForceBand(s.controller).max) << type;
  }
}

TEST(FrontViewOfTheSheet, OtherDotSpacingGivesAFrontViewOfThatSize) {
  const JointPoses poses = JointPoses::load(defaultPosesPath());
  const Scenario s = scenarioOf("name: x\nscene:\n  sheet: {dot_spacing_mm: [300, 200]}\n");
  const SessionConfig config = sessionConfig(s, poses);
  EXPECT_DOUBLE_EQ(config.front_view.zone_width, 0.300);
  EXPECT_DOUBLE_EQ(config.front_view.zone_height, 0.200);
  EXPECT_EQ(config.front_view.size(), cv::Size(601, 401));  // 2 px/mm, both edges included
  const SessionConfig defaults = sessionConfig(scenarioOf("name: x\n"), poses);
  EXPECT_EQ(defaults.front_view.size(), cv::Size(761, 501));
  EXPECT_EQ(defaults.front_view.size(), FrontView().size());
}

// A camera picture of a sheet seen square on at 3 px/mm: a 100 mm circle
// drawn 2 mm wide at the zone's centre, the dots at spacing apart.
struct SquareOnPicture {
  cv::Mat image;
  std::array<Eigen::Vector2d, 4> dots;
};
SquareOnPicture squareOnPicture(const Eigen::Vector2d& spacing) {
  constexpr double kPxPerM = 3000;
  const Eigen::Vector2d centre(700, 500);
  SquareOnPicture p;
  p.image = cv::Mat(1000, 1400, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::circle(p.image, cv::Point(700, 500), static_cast<int>(0.05 * kPxPerM), cv::Scalar(0, 0, 0),
             static_cast<int>(0.002 * kPxPerM), cv::LINE_AA);
  const Eigen::Vector2d half = spacing / 2 * kPxPerM;
  p.dots = {centre + Eigen::Vector2d(-half.x(), -half.y()), centre + Eigen::Vector2d(half.x(), -half.y()),
            centre + Eigen::Vector2d(half.x(), half.y()), centre + Eigen::Vector2d(-half.x(), half.y())};
  return p;
}

TEST(FrontViewOfTheSheet, TheMetricsOfAKnownDrawingScaleWithTheSheet) {
  SheetPolylines expected(1);
  for (double a = 0; a <= 2 * M_PI + 1e-9; a += 0.005)
    expected[0].emplace_back(0.05 * std::cos(a), 0.05 * std::sin(a));
  for (const Eigen::Vector2d& spacing : {Eigen::Vector2d(0.380, 0.250), Eigen::Vector2d(0.300, 0.200)}) {
    SheetConfig sheet;
    sheet.dot_spacing_x = spacing.x();
    sheet.dot_spacing_y = spacing.y();
    const FrontView view = frontViewOf(sheet);
    const SquareOnPicture picture = squareOnPicture(spacing);
    const DrawingImage drawn = drawnImage(warpToFrontView(picture.image, picture.dots, view), view);
    const DrawingComparison c = compareDrawings(pathImage(expected, view), drawn, view);
    EXPECT_LT(c.chamfer_mm, 0.5) << spacing.transpose();
    EXPECT_GT(c.coverage, 0.99) << spacing.transpose();
    EXPECT_LT(c.spurious_ink, 0.01) << spacing.transpose();
    if (spacing.x() != 0.380) {
      // The fixed zone of the default sheet stretches this sheet's drawing
      // by 380/300: a 100 mm circle judged as one of 127 mm.
      const FrontView fixed;
      const DrawingImage stretched = drawnImage(warpToFrontView(picture.image, picture.dots, fixed), fixed);
      const DrawingComparison wrong = compareDrawings(pathImage(expected, fixed), stretched, fixed);
      EXPECT_GT(wrong.chamfer_mm, 5.0);
      EXPECT_LT(wrong.coverage, 0.2);
    }
  }
}

TEST(RunLog, TheColumnsAreTheLogsOwnInItsOrder) {
  std::string header;
  for (const LogColumn& column : logColumns()) header += (header.empty() ? "" : ",") + column.name;
  std::string expected = "time_s";
  for (const char* group : {"q", "q_des", "dq", "effort", "torque"}) {
    for (int i = 0; i < kArmJoints; ++i) expected += "," + std::string(group) + std::to_string(i);
  }
  expected +=
      ",pen_x,pen_y,pen_z,ref_x,ref_y,ref_z,pen_height_m,force_x,force_y,force_z,normal_force_n,true_force_n,"
      "height_offset_m,contact,drawing,stroke";
  EXPECT_EQ(header, expected);
  EXPECT_EQ(logColumnNumber("time_s"), 1);
  EXPECT_EQ(logColumnNumber("q0"), 2);
  EXPECT_EQ(logColumnNumber("q_des0"), 9);
  EXPECT_EQ(logColumnNumber("torque0"), 30);
  EXPECT_THROW(logColumnNumber("no_such_column"), std::logic_error);
}

TEST(RunLog, ARowIsWrittenAsBefore) {
  SessionTick tick;
  tick.time = 1.23456;
  tick.q[0] = 0.5;
  tick.pen_position = Eigen::Vector3d(0.1, 0.2, 0.3);
  tick.normal_force = 4.25;
  tick.contact = true;
  tick.drawing = true;
  tick.stroke = 3;
  const std::string path = ::testing::TempDir() + "/report_log.csv";
  writeLogCsv(path, {tick}, Eigen::Isometry3d::Identity());
  std::ifstream in(path);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  std::string expected = "1.2346,0.5";
  for (int i = 1; i < 5 * kArmJoints; ++i) expected += ",0";
  expected += ",0.1,0.2,0.3,0,0,0,-0.3,0,0,0,4.25,0,0,1,1,3";
  EXPECT_EQ(row, expected);
}

TEST(PlotScript, ItsColumnsAreTheLogs) {
  const std::string script = plotScript(ForceBand());
  EXPECT_NE(script.find("using 1:(column(2+i)) with lines lw 1.5 title 'measured'"), std::string::npos);
  EXPECT_NE(script.find("using 1:(column(9+i)) with lines dt 2"), std::string::npos);
  EXPECT_NE(script.find("using 1:(column(16+i)) with lines title word(names, i+1)"), std::string::npos);
  EXPECT_NE(script.find("rect from graph 0, first 3.5 to graph 1, first 5 "), std::string::npos);
  // Every column named in the script is one of the log's.
  const std::regex named("using 1:'([a-z_]+)'");
  int names = 0;
  for (auto it = std::sregex_iterator(script.begin(), script.end(), named); it != std::sregex_iterator();
       ++it, ++names)
    EXPECT_NO_THROW(plotColumnNumber((*it)[1].str())) << (*it)[1].str();
  EXPECT_EQ(names, 6);
  // plot_data.csv holds those columns and no others, with the log's values.
  EXPECT_EQ(plotColumns().size(), 28u);
  EXPECT_THROW(plotColumnNumber("dq0"), std::logic_error);
  SessionTick tick;
  tick.time = 2.5;
  tick.q[0] = 0.25;
  tick.commanded_torque[6] = -1.5;
  tick.normal_force = 4.25;
  const std::string path = ::testing::TempDir() + "/report_plot_data.csv";
  writeLogCsv(path, {tick, tick, tick}, Eigen::Isometry3d::Identity(), 2, plotColumns());
  std::ifstream in(path);
  std::string header, row;
  std::getline(in, header);
  std::string expected_header;
  for (const std::string& name : plotColumns())
    expected_header += (expected_header.empty() ? "" : ",") + name;
  EXPECT_EQ(header, expected_header);
  int rows = 0;
  while (std::getline(in, row)) {
    ++rows;
    std::vector<std::string> cells;
    std::stringstream split(row);
    for (std::string cell; std::getline(split, cell, ',');) cells.push_back(cell);
    ASSERT_EQ(cells.size(), plotColumns().size());
    EXPECT_EQ(cells[0], "2.5000");
    EXPECT_EQ(cells[static_cast<size_t>(plotColumnNumber("q0") - 1)], "0.25");
    EXPECT_EQ(cells[static_cast<size_t>(plotColumnNumber("torque6") - 1)], "-1.5");
    EXPECT_EQ(cells[static_cast<size_t>(plotColumnNumber("normal_force_n") - 1)], "4.25");
  }
  EXPECT_EQ(rows, 2);  // every second of three ticks
}

TEST(CompareStatistics, MeanStdAndTheThesisValues) {
  Statistic s;
  for (double v : {1.0, 2.0, 3.0, std::nan("")}) s.add(v);
  EXPECT_EQ(s.values.size(), 3u);
  EXPECT_DOUBLE_EQ(s.mean(), 2.0);
  EXPECT_DOUBLE_EQ(s.stddev(), 1.0);
  EXPECT_EQ(s.text(), "2.00 ± 1.00");
  EXPECT_EQ(Statistic().text(), "n/a");
  ScenarioStatistics runs;
  runs.addRun({{"chamfer_mm", 1.5}, {"coverage", nullptr}, {"sheet_residual_px", 0.1}});
  EXPECT_EQ(runs["chamfer_mm"].values.size(), 1u);
  EXPECT_TRUE(runs["coverage"].values.empty());
  EXPECT_TRUE(runs["sheet_residual_px"].values.empty());  // not a compared metric
  EXPECT_EQ(drawingOf("circle_fast_velocity", "velocity"), "circle_fast");
  EXPECT_EQ(drawingOf("velocity", "velocity"), "velocity");
  EXPECT_EQ(thesisMatchValues("circle_slow", "velocity").expected_planned, "0.98 ± 0.56");
  EXPECT_EQ(thesisMatchValues("smiley", "torque").expected_drawn, "5.49");
  EXPECT_EQ(thesisMatchValues("smiley", "impedance").expected_drawn, "");
}

TEST(FailedRunReport, ItsHeadingSaysFailedWhatAndWhyAndAPassedOneSaysPassed) {
  const Scenario scenario = scenarioOf("name: x\n");
  RunContext context;
  context.scenario = &scenario;
  nlohmann::json failed = {{"completed", false},
                           {"passed", false},
                           {"failure", "sheet_not_found"},
                           {"stop_reason", "the sheet's four dots were not found in 40 hand camera pictures"},
                           {"versions", nlohmann::json::object()}};
  const std::string page =
      reportHtml(failed, context, "nothing was drawn", {{"camera_before.png", "Camera before"}});
  EXPECT_NE(page.find("<h2 class='failed'>FAILED: the hand camera did not find the sheet&#39;s four dots"),
            std::string::npos)
      << page;
  EXPECT_NE(page.find("dots were not found in 40 hand camera pictures"), std::string::npos);
  EXPECT_NE(page.find("camera_before.png"), std::string::npos);
  EXPECT_EQ(page.find("drawn.png"), std::string::npos) << "a picture that was not taken is not shown";
  EXPECT_EQ(page.find("PASSED"), std::string::npos);
  // A drawing that missed a bound is no pass either.
  nlohmann::json missed = {{"completed", true},
                           {"passed", false},
                           {"failure", "bounds_missed"},
                           {"bounds_missed", {"coverage 0.5 below 0.9"}},
                           {"versions", nlohmann::json::object()}};
  const std::string missed_page = reportHtml(missed, context, "", {});
  EXPECT_NE(missed_page.find("FAILED: the drawing missed its bounds"), std::string::npos);
  EXPECT_NE(missed_page.find("coverage 0.5 below 0.9"), std::string::npos);
  nlohmann::json passed = {{"completed", true}, {"passed", true}, {"versions", nlohmann::json::object()}};
  const std::string passed_page = reportHtml(passed, context, "", {});
  EXPECT_NE(passed_page.find("PASSED"), std::string::npos);
  EXPECT_EQ(passed_page.find("FAILED"), std::string::npos);
}

TEST(FailedRunReport, TheFailureNamesEachWayARunEndsShortOfAPass) {
  SessionResult session;
  session.completed = true;
  EXPECT_EQ(failureOf(session, {}), "");
  EXPECT_EQ(failureOf(session, {"coverage"}), "bounds_missed");
  session.completed = false;
  EXPECT_EQ(failureOf(session, {}), "safe_stop");
  session.robot_fault = true;
  EXPECT_EQ(failureOf(session, {}), "robot_fault");
  session.interrupted_by = SIGINT;
  EXPECT_EQ(failureOf(session, {}), "interrupted");
  session.failure = SessionFailure::kOutOfReach;
  EXPECT_EQ(failureOf(session, {}), "out_of_reach");
  for (SessionFailure failure : kSessionFailures) {
    const MetricInfo* info = findMetric("failure");
    ASSERT_NE(info, nullptr);
    EXPECT_NE(std::string(info->meaning).find(failureName(failure)), std::string::npos)
        << failureName(failure);
  }
}

TEST(FailedRunReport, TheDotSearchViewMarksWhatTheSearchFound) {
  SheetEstimate seen;
  seen.frames = 40;
  seen.last_frame.image = cv::Mat(200, 300, CV_8UC3, cv::Scalar(90, 90, 90));
  seen.dot_candidates = {Eigen::Vector2d(100, 120), Eigen::Vector2d(250, 150)};
  const cv::Mat view = dotSearchPicture(seen, false);
  // The picture under a caption band, nothing of it covered.
  ASSERT_EQ(view.cols, seen.last_frame.image.cols);
  const int band = view.rows - seen.last_frame.image.rows;
  EXPECT_GT(band, 10);
  EXPECT_EQ(view.at<cv::Vec3b>(band, 0), cv::Vec3b(90, 90, 90));
  // A red ring around each blob, the blob's own pixel left as it was.
  for (const Eigen::Vector2d& p : seen.dot_candidates) {
    const cv::Vec3b ring = view.at<cv::Vec3b>(static_cast<int>(p.y()) + band, static_cast<int>(p.x()) + 12);
    EXPECT_GT(ring[2], 200) << "no red mark at " << p.transpose();
    EXPECT_LT(ring[1], 60);
    EXPECT_EQ(view.at<cv::Vec3b>(static_cast<int>(p.y()) + band, static_cast<int>(p.x())),
              cv::Vec3b(90, 90, 90));
  }
  EXPECT_EQ(seen.last_frame.image.at<cv::Vec3b>(120, 112), cv::Vec3b(90, 90, 90))
      << "the picture was drawn on";
  // Found: the four dots in green.
  SheetEstimate found = seen;
  found.dot_pixels = {Eigen::Vector2d(50, 50), Eigen::Vector2d(250, 50), Eigen::Vector2d(250, 170),
                      Eigen::Vector2d(50, 170)};
  const cv::Mat dots = dotSearchPicture(found, true);
  const cv::Vec3b ring = dots.at<cv::Vec3b>(170 + band, 62);
  EXPECT_GT(ring[1], 150);
  EXPECT_LT(ring[2], 60);
  EXPECT_TRUE(dotSearchPicture(SheetEstimate{}, false).empty());
}

}  // namespace
}  // namespace baxter
