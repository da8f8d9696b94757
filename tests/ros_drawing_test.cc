// The same program on a Baxter over ROS: baxter-twin-ros as the robot,
// `baxter-draw run --backend ros` as the client, a real rosmaster on a
// free port. The drawing must come out as the direct simulation's; every
// fault must end in a clean stop with a clear message.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "io/result_folder.h"
#include "ros_support.h"

namespace baxter {
namespace {

using test::ChildProcess;
using test::RosMaster;
namespace fs = std::filesystem;

const std::string kScenario =
    std::string(BAXTER_SOURCE_DIR) + "/scenarios/thesis/rectangle_fast_velocity.yaml";

nlohmann::json metricsOf(const fs::path& folder) {
  const std::string text = test::readFile(folder / "metrics.json");
  if (text.empty()) return nlohmann::json::object();
  return nlohmann::json::parse(text);
}

std::vector<std::string> client(const fs::path& out, std::vector<std::string> extra = {},
                                const std::string& scenario = kScenario) {
  std::vector<std::string> argv{
      test::program("baxter-draw"), "run", scenario, "--backend", "ros", "--out", out.string()};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return argv;
}

std::vector<std::string> twin(std::vector<std::string> extra = {}, const std::string& scenario = kScenario) {
  std::vector<std::string> argv{test::program("baxter-twin-ros"), "--scenario", scenario};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return argv;
}

// `baxter-draw report` on the bag of the run in folder/ros, into
// folder/report: it must judge the drawing as the run did (exit status
// `status`, done with or without every bound met); its metrics.json.
void reportFromBag(const fs::path& folder, int status, nlohmann::json& rebuilt) {
  ChildProcess report({test::program("baxter-draw"), "report", (folder / "ros" / "run.bag").string(), "--out",
                       (folder / "report").string()},
                      folder / "report.log");
  const int rebuilt_status = report.wait(60.0);
  EXPECT_EQ(rebuilt_status, status) << "the bag's report judges the drawing as its run did";
  ASSERT_TRUE(rebuilt_status == 0 || rebuilt_status == 2) << report.output();
  rebuilt = metricsOf(folder / "report");
}

TEST(RosDrawing, DrawsAsTheDirectSimulationDoesAndTheBagRebuildsTheReport) {
  const fs::path folder = test::testFolder("ros_drawing");
  RosMaster master(folder);
  ChildProcess robot(twin(), folder / "twin.log");
  ChildProcess run(client(folder / "ros", {"--yes"}), folder / "client.log");
  const int status = run.wait(120.0);
  // Done (0), or done and short of a bound (2): the bounds are the direct
  // simulation's, and a real-time loop on a loaded 2-core machine may miss
  // one by a little (chamfer 0.90 mm against 0.8 with 9 late ticks of 16000
  // seen); what this test holds is that it draws as the simulation does.
  ASSERT_TRUE(status == 0 || status == 2) << status << "\n" << run.output() << "\ntwin:\n" << robot.output();
  const nlohmann::json ros = metricsOf(folder / "ros");
  ASSERT_TRUE(ros.value("completed", false)) << ros.dump(2);
  EXPECT_TRUE(fs::exists(folder / "ros" / "run.bag"));
  // The bag's chunks are LZ4-compressed (rosbag writes the method into each
  // chunk's header), the robot's part and the session's record alike.
  const std::string bag = test::readFile(folder / "ros" / "run.bag");
  size_t chunks = 0, plain = 0;
  for (size_t at = bag.find("compression="); at != std::string::npos; at = bag.find("compression=", at + 1)) {
    ++chunks;
    if (bag.compare(at, 16, "compression=none") == 0) ++plain;
  }
  EXPECT_GT(chunks, 2u);
  EXPECT_EQ(plain, 0u) << "uncompressed chunks in the bag";
  EXPECT_GT(ros.value("ros_ticks", 0), 5000);
  std::cout << "over ROS: chamfer " << ros["chamfer_mm"] << " mm, " << ros["ros_missed_ticks"]
            << " missed ticks of " << ros["ros_ticks"] << ", longest gap " << ros["ros_max_tick_gap_ms"]
            << " ms, oldest state " << ros["ros_max_state_age_ms"] << " ms\n";

  // The direct simulation of the same scenario and seed.
  ChildProcess direct(
      {test::program("baxter-draw"), "run", kScenario, "--quiet", "--out", (folder / "sim").string()},
      folder / "sim.log");
  ASSERT_EQ(direct.wait(120.0), 0) << direct.output();
  const nlohmann::json sim = metricsOf(folder / "sim");
  EXPECT_NEAR(ros["chamfer_mm"].get<double>(), sim["chamfer_mm"].get<double>(), 0.5)
      << "ROS " << ros["chamfer_mm"] << " mm, direct " << sim["chamfer_mm"] << " mm";

  // The bag alone gives the same report.
  nlohmann::json rebuilt;
  ASSERT_NO_FATAL_FAILURE(reportFromBag(folder, status, rebuilt));
  EXPECT_NEAR(rebuilt["chamfer_mm"].get<double>(), ros["chamfer_mm"].get<double>(), 1e-9);
  EXPECT_NEAR(rebuilt["coverage"].get<double>(), ros["coverage"].get<double>(), 1e-9);
  EXPECT_GT(rebuilt["recorded_messages"].value("/robot/joint_states", 0), 10000);
  EXPECT_GT(rebuilt["recorded_messages"].value("/robot/limb/right/joint_command", 0), 5000);
  for (const char* file : {"drawn.png", "log.csv", "report.html", "plot_forces.png"}) {
    EXPECT_TRUE(fs::exists(folder / "report" / file)) << file;
  }
}

// The default sheet estimate over ROS: the camera's, its plane touched at
// three points of a small circle with the force estimated from Baxter's
// joint efforts, as in the direct simulation; the bag keeps the touch.
TEST(RosDrawing, TheSheetIsTouchedOverRosAsInTheDirectSimulation) {
  const fs::path folder = test::testFolder("ros_touch");
  const std::string scenario =
      std::string(BAXTER_SOURCE_DIR) + "/tests/fixtures/scenarios/touch_small_circle.yaml";
  RosMaster master(folder);
  ChildProcess robot(twin({}, scenario), folder / "twin.log");
  ChildProcess run(client(folder / "ros", {"--yes"}, scenario), folder / "client.log");
  const int status = run.wait(120.0);
  ASSERT_TRUE(status == 0 || status == 2) << status << "\n" << run.output() << "\ntwin:\n" << robot.output();
  const nlohmann::json ros = metricsOf(folder / "ros");
  ASSERT_TRUE(ros.value("completed", false)) << ros.dump(2);
  EXPECT_EQ(ros.value("sheet_estimate", std::string()), "visual_then_touch");
  EXPECT_EQ(ros.value("touch_points", std::string()), "drawing");
  EXPECT_GT(ros.value("touch_time_s", 0.0), 5.0);
  ASSERT_TRUE(ros.contains("touch_contacts_mm")) << ros.dump(2);

  ChildProcess direct(
      {test::program("baxter-draw"), "run", scenario, "--quiet", "--out", (folder / "sim").string()},
      folder / "sim.log");
  ASSERT_EQ(direct.wait(120.0), 0) << direct.output();
  const nlohmann::json sim = metricsOf(folder / "sim");
  ASSERT_TRUE(sim.contains("touch_contacts_mm"));
  EXPECT_LT(sim.value("plane_height_error_mm", 1e9), 0.4) << "the direct run's touched plane";
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(ros["touch_contacts_mm"][i][k].get<double>(), sim["touch_contacts_mm"][i][k].get<double>(),
                  1.0)
          << "contact " << i << " axis " << k;
    }
  }
  EXPECT_NEAR(ros["chamfer_mm"].get<double>(), sim["chamfer_mm"].get<double>(), 0.5);

  nlohmann::json rebuilt;
  ASSERT_NO_FATAL_FAILURE(reportFromBag(folder, status, rebuilt));
  EXPECT_EQ(rebuilt.value("sheet_estimate", std::string()), "visual_then_touch");
  EXPECT_EQ(rebuilt["touch_points"], ros["touch_points"]);
  EXPECT_EQ(rebuilt["touch_contacts_mm"], ros["touch_contacts_mm"]);
  EXPECT_EQ(rebuilt["touch_forces_n"], ros["touch_forces_n"]);
  EXPECT_NEAR(rebuilt["touch_time_s"].get<double>(), ros["touch_time_s"].get<double>(), 1e-9);
}

// Completing a drawing over ROS: the same session code, judged by the hand
// camera alone (the served twin's truth is not the robot program's), draws
// the stretch a sheet believed high left out, as the direct simulation does;
// the bag keeps the passes.
TEST(RosDrawing, TheCompletionDrawsWhatTheCameraFindsMissingAsInTheDirectSimulation) {
  const fs::path folder = test::testFolder("ros_completion");
  const std::string scenario =
      std::string(BAXTER_SOURCE_DIR) + "/tests/fixtures/scenarios/completion_small_circle.yaml";
  RosMaster master(folder);
  ChildProcess robot(twin({}, scenario), folder / "twin.log");
  ChildProcess run(client(folder / "ros", {"--yes"}, scenario), folder / "client.log");
  const int status = run.wait(150.0);
  ASSERT_TRUE(status == 0 || status == 2) << status << "\n" << run.output() << "\ntwin:\n" << robot.output();
  const nlohmann::json ros = metricsOf(folder / "ros");
  ASSERT_TRUE(ros.value("completed", false)) << ros.dump(2);
  EXPECT_FALSE(ros.contains("truth_coverage")) << "the robot program has no truth";
  EXPECT_LT(ros.value("first_pass_coverage", 1.0), 0.9) << "the premise: the landing lost a stretch";
  EXPECT_GT(ros.value("coverage", 0.0), 0.97);
  EXPECT_EQ(ros.value("completion_passes", -1), 1);
  EXPECT_EQ(ros.value("completion_remaining_stretches", -1), 0);
  EXPECT_NEAR(ros.value("completion_paper_offset_mm", 0.0), 20.0, 1.5) << "the paper where the pen found it";

  ChildProcess direct(
      {test::program("baxter-draw"), "run", scenario, "--quiet", "--out", (folder / "sim").string()},
      folder / "sim.log");
  ASSERT_EQ(direct.wait(120.0), 0) << direct.output();
  const nlohmann::json sim = metricsOf(folder / "sim");
  EXPECT_GT(sim.value("truth_coverage", 0.0), 0.98) << "the direct run's true ink, completed";
  EXPECT_EQ(ros["completion_strokes"], sim["completion_strokes"]);
  EXPECT_NEAR(ros["completion_length_mm"].get<double>(), sim["completion_length_mm"].get<double>(), 3.0);
  EXPECT_NEAR(ros["first_pass_coverage"].get<double>(), sim["first_pass_coverage"].get<double>(), 0.05);

  nlohmann::json rebuilt;
  ASSERT_NO_FATAL_FAILURE(reportFromBag(folder, status, rebuilt));
  for (const char* key : {"completion_passes", "completion_strokes", "first_pass_coverage",
                          "completion_remaining_stretches", "completion_detail"})
    EXPECT_EQ(rebuilt[key], ros[key]) << key;
  EXPECT_NEAR(rebuilt["completion_length_mm"].get<double>(), ros["completion_length_mm"].get<double>(), 1e-9);
}

// Calibrating the rig over ROS: the served twin's hand camera 10 mm and 2
// degrees off its mount and its pen 5 mm off; run --calibrate finds both by
// the same session code and draws the circle in place: within 1 mm by the
// twin's truth, which the served twin keeps when it stops (--truth-out) and
// the bag's report reads (report --truth), and by the hand camera against
// the dots (which no mount error moves). The direct simulation without the
// calibration misses its place by centimetres.
TEST(RosDrawing, ACalibrationFirstLandsTheDrawingInPlaceDespiteTheMountAndThePen) {
  const fs::path folder = test::testFolder("ros_calibration");
  const std::string scenario =
      std::string(BAXTER_SOURCE_DIR) + "/tests/fixtures/scenarios/calibration_ros_circle.yaml";
  RosMaster master(folder);
  ChildProcess robot(twin({"--truth-out", (folder / "truth").string()}, scenario), folder / "twin.log");
  ChildProcess run(client(folder / "ros", {"--yes", "--calibrate"}, scenario), folder / "client.log");
  const int status = run.wait(240.0);
  ASSERT_EQ(status, 0) << run.output() << "\ntwin:\n" << robot.output();
  // The served twin stops and leaves its truth; the bag's report is judged by it.
  robot.signal(SIGTERM);
  ASSERT_EQ(robot.wait(30.0), 0) << robot.output();
  ASSERT_TRUE(fs::exists(folder / "truth" / "truth.json")) << robot.output();
  ChildProcess report({test::program("baxter-draw"), "report", (folder / "ros" / "run.bag").string(),
                       "--truth", (folder / "truth").string(), "--out", (folder / "judged").string()},
                      folder / "judged.log");
  ASSERT_EQ(report.wait(60.0), 0) << report.output();
  const nlohmann::json judged = metricsOf(folder / "judged");
  EXPECT_LT(judged.value("truth_drawing_offset_mm", 99.0), 1.0) << "within 1 mm of its place, truly";
  EXPECT_GT(judged.value("truth_coverage", 0.0), 0.97);
  EXPECT_LT(judged.value("truth_spurious_ink", 1.0), 0.02) << "the calibration's marks blanked";
  EXPECT_LT(judged.value("plane_position_error_mm", 99.0), 3.0);
  EXPECT_FALSE(judged.value("truth_from", std::string()).empty());
  const nlohmann::json ros = metricsOf(folder / "ros");
  EXPECT_EQ(ros.value("calibration_applied", false), true);
  EXPECT_FALSE(ros.contains("calibration_camera_error_mm")) << "the robot program has no truth";
  EXPECT_EQ(ros.value("calibration_views", 0), 5);
  EXPECT_EQ(ros.value("calibration_marks", 0), 4);
  EXPECT_GT(ros.value("calibration_camera_change_deg", 0.0), 1.5) << "the mount's turn was found";
  EXPECT_LT(ros.value("drawing_offset_mm", 99.0), 1.5);
  EXPECT_GT(ros.value("coverage", 0.0), 0.97);
  EXPECT_TRUE(fs::exists(folder / "ros" / "calibration.yaml"));
  EXPECT_TRUE(fs::exists(folder / "ros" / "calibration_marks.png"));

  ChildProcess direct(
      {test::program("baxter-draw"), "run", scenario, "--quiet", "--out", (folder / "sim").string()},
      folder / "sim.log");
  EXPECT_EQ(direct.wait(120.0), 2) << "the premise: uncalibrated, the circle misses its bounds\n"
                                   << direct.output();
  const nlohmann::json sim = metricsOf(folder / "sim");
  EXPECT_GT(sim.value("truth_drawing_offset_mm", 0.0), 10.0);
  EXPECT_GT(sim.value("drawing_offset_mm", 0.0), 10.0) << "the camera sees it as the truth does";
}

TEST(RosFaults, NoMasterIsAClearErrorWithinFiveSeconds) {
  const fs::path folder = test::testFolder("ros_no_master");
  const std::string uri = "http://127.0.0.1:" + std::to_string(test::freePort());
  setenv("ROS_MASTER_URI", uri.c_str(), 1);
  const auto start = std::chrono::steady_clock::now();
  ChildProcess run(client(folder / "out", {"--yes"}), folder / "client.log");
  const int status = run.wait(20.0);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(status, 1);
  EXPECT_LT(seconds, 5.0);
  EXPECT_NE(run.output().find("no ROS master answers at " + uri), std::string::npos) << run.output();
}

TEST(RosFaults, AnEStoppedRobotIsNotMoved) {
  const fs::path folder = test::testFolder("ros_estop");
  RosMaster master(folder);
  ChildProcess robot(twin({"--estop"}), folder / "twin.log");
  ChildProcess run(client(folder / "out", {"--yes"}), folder / "client.log");
  EXPECT_EQ(run.wait(30.0), 1);
  EXPECT_NE(run.output().find("the robot is e-stopped (button pressed, user)"), std::string::npos)
      << run.output();
  EXPECT_FALSE(fs::exists(folder / "out"));
}

TEST(RosFaults, WithoutConfirmationNothingMoves) {
  const fs::path folder = test::testFolder("ros_unconfirmed");
  RosMaster master(folder);
  ChildProcess robot(twin(), folder / "twin.log");
  ChildProcess run(client(folder / "out"), folder / "client.log");  // no --yes, no terminal
  EXPECT_EQ(run.wait(30.0), 1);
  EXPECT_NE(run.output().find("nobody confirmed it: pass --yes"), std::string::npos) << run.output();
}

TEST(RosFaults, ADryRunSendsNoCommand) {
  const fs::path folder = test::testFolder("ros_dry_run");
  RosMaster master(folder);
  ChildProcess robot(twin({"--enabled"}), folder / "twin.log");
  ChildProcess run(client(folder / "out", {"--dry-run"}), folder / "client.log");  // needs no --yes
  const int status = run.wait(120.0);
  EXPECT_TRUE(status == 0 || status == 1 || status == 2) << run.output();
  EXPECT_NE(run.output().find("dry run: no commands sent"), std::string::npos) << run.output();
  // The arm stayed where it was: the right arm's joints in the log barely move.
  const std::string log = test::readFile(folder / "out" / "log.csv");
  ASSERT_FALSE(log.empty()) << run.output();
  std::istringstream lines(log);
  std::string line;
  std::getline(lines, line);  // header: time_s, q0 ...
  double first = std::nan(""), low = 1e9, high = -1e9;
  while (std::getline(lines, line)) {
    std::istringstream cells(line);
    std::string time, q0;
    std::getline(cells, time, ',');
    std::getline(cells, q0, ',');
    const double value = std::stod(q0);
    if (std::isnan(first)) first = value;
    low = std::min(low, value);
    high = std::max(high, value);
  }
  EXPECT_LT(high - low, 0.002) << "right_s0 moved from " << low << " to " << high << " rad";
  // Nothing moves, so nothing is waited for above the strokes.
  const std::string effective = test::readFile(folder / "out" / "scenario.yaml");
  EXPECT_NE(effective.find("settle_distance: 0\n"), std::string::npos) << effective;
}

TEST(RosFaults, ASilentCameraStopsTheRobot) {
  const fs::path folder = test::testFolder("ros_camera");
  RosMaster master(folder);
  ChildProcess robot(twin({"--no-camera"}), folder / "twin.log");
  ChildProcess run(client(folder / "out", {"--yes"}), folder / "client.log");
  EXPECT_EQ(run.wait(60.0), 1);
  EXPECT_NE(run.output().find("no picture on /cameras/left_hand_camera/image"), std::string::npos)
      << run.output();
  EXPECT_NE(run.output().find("the hand camera is silent"), std::string::npos);
}

TEST(RosFaults, TheRobotGoingAwayMidDrawingIsACleanStopAndNothingIsLost) {
  const fs::path folder = test::testFolder("ros_killed");
  RosMaster master(folder);
  ChildProcess robot(twin(), folder / "twin.log");
  ChildProcess run(client(folder / "out", {"--yes"}), folder / "client.log");
  ASSERT_TRUE(run.waitForOutput("  drawing 1", 60.0)) << run.output();
  robot.signal(SIGKILL);
  const auto killed = std::chrono::steady_clock::now();
  EXPECT_EQ(run.wait(20.0), 1) << run.output();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - killed).count();
  EXPECT_LT(seconds, 5.0);
  EXPECT_NE(run.output().find("the robot was stopped: no joint states on /robot/joint_states"),
            std::string::npos)
      << run.output();
  // What was measured is kept: the log, the metrics, the bag.
  const nlohmann::json m = metricsOf(folder / "out");
  EXPECT_FALSE(m.value("completed", true));
  EXPECT_TRUE(fs::exists(folder / "out" / "log.csv"));
  EXPECT_TRUE(fs::exists(folder / "out" / "run.bag"));
}

TEST(RosFaults, CtrlCIsACleanStop) {
  const fs::path folder = test::testFolder("ros_interrupted");
  RosMaster master(folder);
  ChildProcess robot(twin(), folder / "twin.log");
  ChildProcess run(client(folder / "out", {"--yes"}), folder / "client.log");
  ASSERT_TRUE(run.waitForOutput("  drawing 1", 60.0)) << run.output();
  run.signal(SIGINT);
  EXPECT_EQ(run.wait(20.0), 130) << run.output();
  EXPECT_NE(run.output().find("interrupted by Ctrl-C"), std::string::npos) << run.output();
  EXPECT_TRUE(isResultFolder((folder / "out").string())) << run.output();
  EXPECT_TRUE(fs::exists(folder / "out" / "run.bag"));
  EXPECT_TRUE(robot.running()) << "the robot side is untouched";
}

}  // namespace
}  // namespace baxter
