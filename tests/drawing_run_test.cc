// The core's one drawing run (session/drawing_run.h) on the twin, as every
// program runs it: the scenario's settings reach the robot through the real
// session loop, not through a copy of it in a test rig.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <vector>

#include "backend/truth_snapshot.h"

#include "mujoco_twin.h"
#include "report/drawing_metrics.h"
#include "scenario/scenario.h"
#include "session/drawing_run.h"
#include "twin_motion.h"

namespace baxter {
namespace {

// The twin, with a record of the speed ratio each right-arm command was
// sent under.
class RecordingBackend : public RobotBackend {
 public:
  explicit RecordingBackend(MujocoTwin& twin) : twin_(twin) {}
  void read(RobotState& state) override { twin_.read(state); }
  void write(ArmSide arm, const ArmCommand& command) override {
    if (arm == ArmSide::kRight && command.mode == CommandMode::kPosition) ratio_of_commands.push_back(ratio_);
    twin_.write(arm, command);
  }
  void setPositionSpeedRatio(ArmSide arm, double ratio) override {
    if (arm == ArmSide::kRight) ratio_ = ratio;
    twin_.setPositionSpeedRatio(arm, ratio);
  }
  bool grabLeftHandImage(CameraFrame& frame) override { return twin_.grabLeftHandImage(frame); }
  void setLeftHandCameraResolution(int width, int height) override {
    if (refuse_camera_modes) throw std::runtime_error("the camera refuses");
    twin_.setLeftHandCameraResolution(width, height);
  }
  double time() const override { return twin_.time(); }
  void waitForNextTick() override { twin_.waitForNextTick(); }
  double controlPeriod() const override { return twin_.controlPeriod(); }
  std::string description() const override { return twin_.description(); }

  std::vector<double> ratio_of_commands;
  bool refuse_camera_modes = false;  // setLeftHandCameraResolution throws

 private:
  MujocoTwin& twin_;
  double ratio_ = -1.0;  // none set yet
};

using test::twinSetup;

TEST(DrawingRun, TheScenariosSpeedRatioIsWhatThePositionControlledRobotReceives) {
  Scenario scenario =
      loadScenario(std::string(BAXTER_SOURCE_DIR) + "/scenarios/thesis/circle_mark_position.yaml");
  scenario.controller.position.speed_ratio = 0.4;
  MujocoTwin twin(scenario.twin);
  RecordingBackend robot(twin);
  const DrawingRunSetup setup = twinSetup(robot, twin);
  StrokePlan plan = planScenario(scenario);
  const size_t samples = plan.trajectory.samples.size();
  const DrawingRunResult run = runDrawing(scenario, std::move(plan), setup);
  ASSERT_TRUE(run.session.completed) << run.session.stop_reason;
  size_t at_scenario_ratio = 0;
  for (double ratio : robot.ratio_of_commands) at_scenario_ratio += ratio == 0.4;
  // Every tick of the drawing (every sample, and the ticks the session held
  // a settle sample) went out at the scenario's ratio, and the moves
  // between phases at their own (1).
  EXPECT_EQ(at_scenario_ratio, run.session.log.size());
  EXPECT_GE(run.session.log.size(), samples);
  EXPECT_GT(robot.ratio_of_commands.size(), run.session.log.size());
  EXPECT_EQ(robot.ratio_of_commands.back(), 1.0);
  EXPECT_EQ(run.metrics.value("backend", std::string()), twin.description());
  EXPECT_TRUE(run.metrics.contains("plane_position_error_mm"));  // the truth was used
}

// The twin's truth kept in a folder (what baxter-twin-ros --truth-out
// writes when it stops) judges the drawing afterwards exactly as the twin
// judged it while it ran; a broken folder is refused naming the file and
// the field.
TEST(DrawingRun, TheTwinsTruthKeptInAFolderJudgesTheDrawingAsTheTwinDid) {
  namespace fs = std::filesystem;
  Scenario scenario =
      loadScenario(std::string(BAXTER_SOURCE_DIR) + "/scenarios/thesis/circle_mark_position.yaml");
  scenario.twin.perturbations.pen_tip_offset_mm = {2.0, -1.5, 0.0};  // a drawing off its place
  MujocoTwin twin(scenario.twin);
  const DrawingRunResult run = runDrawing(scenario, planScenario(scenario), twinSetup(twin, twin));
  ASSERT_TRUE(run.session.completed) << run.session.stop_reason;
  const fs::path folder = fs::path(::testing::TempDir()) / "baxter_truth_snapshot";
  fs::remove_all(folder);
  fs::create_directories(folder);
  saveTruthSnapshot(folder.string(), twin, twin.time());
  const TruthSnapshot truth = TruthSnapshot::load(folder.string());
  EXPECT_EQ(truth.time(), twin.time());
  EXPECT_TRUE(truth.trueSheetPose().isApprox(twin.trueSheetPose(), 1e-12));
  EXPECT_TRUE(truth.trueHandCameraMount().isApprox(twin.trueHandCameraMount(), 1e-12));
  EXPECT_TRUE(truth.truePenTipOffset().isApprox(twin.truePenTipOffset(), 1e-12));
  EXPECT_EQ(truth.contactTimeline().size(), twin.contactTimeline().size());
  EXPECT_EQ(cv::countNonZero(truth.inkImage() != twin.inkImage()), 0);
  const Eigen::Vector2d p(0.031, -0.017);
  EXPECT_NEAR(truth.inkPixel(p).x, twin.inkPixel(p).x, 1e-9);
  EXPECT_NEAR(truth.inkPixel(p).y, twin.inkPixel(p).y, 1e-9);

  // The session judged again with the folder's truth, as `report --truth` does.
  SessionResult again = run.session;
  DrawingSession::evaluate(again, run.plan.trajectory, sessionConfig(scenario, twin.scene().poses()), &truth);
  RunContext context = run.context;
  context.true_rMo = truth.trueSheetPose();
  const nlohmann::json judged = drawingMetrics(again, context);
  ASSERT_GT(run.metrics.value("truth_drawing_offset_mm", 0.0), 1.0) << "the premise: off its place";
  for (const char* key :
       {"truth_chamfer_mm", "truth_coverage", "truth_spurious_ink", "truth_drawing_offset_mm",
        "truth_ink_length_mm", "plane_position_error_mm", "plane_normal_error_deg"}) {
    ASSERT_TRUE(judged.contains(key)) << key;
    EXPECT_NEAR(judged[key].get<double>(), run.metrics[key].get<double>(), 1e-9) << key;
  }

  // Broken folders.
  auto refused = [&](const std::string& what) {
    try {
      TruthSnapshot::load(folder.string());
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
      return;
    }
    ADD_FAILURE() << "accepted, expected: " << what;
  };
  const fs::path file = folder / "truth.json";
  std::string text;
  {
    std::ifstream in(file);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  auto write = [&](const std::string& t) { std::ofstream(file) << t; };
  std::string no_pose = text;
  no_pose.replace(no_pose.find("\"sheet_pose\""), 12, "\"sheet_posex\"");
  write(no_pose);
  refused("truth.json: sheet_pose: missing");
  write(text.substr(0, text.size() / 2));
  refused("truth.json: not JSON");
  write(text);
  fs::remove(folder / "truth_ink.png");
  refused("truth_ink.png");
  fs::remove_all(folder);
}

// A wide-angle lens on the hand camera: reported (camera_info's D), the
// backend takes it out of every picture and the drawing lands as without
// a lens; not reported, the camera's estimate of the sheet is centimetres
// off and the camera's own judgement of the drawing with it.
TEST(DrawingRun, AReportedLensIsTakenOutOfThePicturesAndAnUnreportedOneMisleadsTheCamera) {
  auto draw = [](bool reported) {
    Scenario scenario = loadScenario(std::string(BAXTER_SOURCE_DIR) + "/scenarios/default.yaml");
    scenario.twin.perturbations.lens_distortion = {-0.3, 0.1, 0.0, 0.0, -0.015};
    scenario.twin.perturbations.lens_distortion_reported = reported;
    MujocoTwin twin(scenario.twin);
    EXPECT_EQ(hasDistortion(twin.reportedLensDistortion(TwinCamera::kLeftHand)), reported);
    const DrawingRunResult run = runDrawing(scenario, planScenario(scenario), twinSetup(twin, twin));
    EXPECT_TRUE(run.session.completed) << run.session.stop_reason;
    return run.metrics;
  };
  const nlohmann::json reported = draw(true);
  EXPECT_LT(reported.value("before_touch_plane_position_error_mm", 99.0), 1.5);
  EXPECT_LT(reported.value("truth_drawing_offset_mm", 99.0), 0.8);
  EXPECT_GT(reported.value("truth_coverage", 0.0), 0.98);
  EXPECT_GT(reported.value("coverage", 0.0), 0.96) << "the camera judges as the truth does";
  const nlohmann::json unreported = draw(false);
  EXPECT_GT(unreported.value("before_touch_plane_position_error_mm", 0.0), 10.0);
  EXPECT_LT(unreported.value("coverage", 1.0), 0.5) << "the camera's judgement misled too";
}

// The pen slips 3 mm into the gripper halfway through the smiley, while it
// presses on the paper: the impedance controller, which presses with a
// force, draws on as if nothing happened; the position controller, which
// aims at where the model puts the paper, lifts the pen off it for the rest
// of the drawing (unslipped it covers 0.989, README's matrix table).
TEST(DrawingRun, APenThatSlipsInTheGripperIsFollowedByTheForceAndLostByThePosition) {
  auto draw = [](ControllerType type) {
    Scenario scenario = loadScenario(std::string(BAXTER_SOURCE_DIR) + "/scenarios/default.yaml");
    scenario.controller.type = type;
    scenario.twin.perturbations.pen_slip_time_s = 45.0;  // the drawing runs from about 33 s to 66 s
    scenario.twin.perturbations.pen_slip_mm = -3.0;
    MujocoTwin twin(scenario.twin);
    const DrawingRunResult run = runDrawing(scenario, planScenario(scenario), twinSetup(twin, twin));
    EXPECT_TRUE(run.session.completed) << run.session.stop_reason;
    EXPECT_NEAR(twin.truePenTipOffset().z(), -0.003, 1e-12) << "the pen slipped";
    return run.metrics;
  };
  const nlohmann::json force = draw(ControllerType::kImpedance);
  EXPECT_GT(force.value("truth_coverage", 0.0), 0.98);
  EXPECT_LT(force.value("truth_longest_break_mm", 99.0), 1.0);
  const nlohmann::json position = draw(ControllerType::kPosition);
  EXPECT_LT(position.value("truth_coverage", 1.0), 0.9);
  EXPECT_GT(position.value("truth_longest_break_mm", 0.0), 50.0);
}

// The final picture: close over the sheet in 1280x800 at under 0.7 mm per
// pixel; from the initial pose in the estimate's 640x400 window when the
// scenario asks for it or the camera refuses the mode, saying why. The left
// arm is back at its initial pose either way.
TEST(DrawingRun, TheFinalPictureIsTakenCloseOverTheSheetOrFromTheInitialPoseSayingWhy) {
  const Scenario base =
      loadScenario(std::string(BAXTER_SOURCE_DIR) + "/scenarios/thesis/circle_mark_impedance.yaml");
  struct Case {
    double camera_height;
    bool refuse;
    const char* pose;
    int width;
    double min_mm_per_px, max_mm_per_px;
    const char* note;
  };
  for (const Case& c : {Case{0.27, false, "close", 1280, 0.6, 0.7, ""},
                        Case{0.27, true, "initial", 640, 1.3, 1.7, "could not take the close picture"},
                        Case{0.0, false, "initial", 640, 1.3, 1.7, ""}}) {
    SCOPED_TRACE(std::string(c.pose) + (c.refuse ? ", refused" : ""));
    Scenario scenario = base;
    scenario.final_picture.camera_height = c.camera_height;
    MujocoTwin twin(scenario.twin);
    RecordingBackend robot(twin);
    robot.refuse_camera_modes = c.refuse;
    const DrawingRunSetup setup = twinSetup(robot, twin);
    const DrawingRunResult run = runDrawing(scenario, planScenario(scenario), setup);
    ASSERT_TRUE(run.session.completed) << run.session.stop_reason;
    EXPECT_EQ(run.metrics.value("final_picture_pose", std::string()), c.pose);
    EXPECT_EQ(run.session.camera_after.image.cols, c.width);
    EXPECT_EQ(run.session.camera_before.image.cols, 640);
    const double mm_per_px = run.metrics.value("final_picture_mm_per_px", 0.0);
    EXPECT_GE(mm_per_px, c.min_mm_per_px);
    EXPECT_LE(mm_per_px, c.max_mm_per_px);
    const std::string note = run.metrics.value("final_picture_note", std::string());
    if (*c.note) {
      EXPECT_NE(note.find(c.note), std::string::npos) << note;
    } else {
      EXPECT_TRUE(note.empty()) << note;
    }
    // The drawing is judged from the picture, whichever it is.
    EXPECT_GE(run.metrics.value("coverage", 0.0), 0.95);
    RobotState state;
    twin.read(state);
    EXPECT_LT((state.left.position - twin.scene().poses().get("drawing_ready").left).cwiseAbs().maxCoeff(),
              0.01);
  }
}

// The thesis's torque gains leave the arm underdamped: after the pen-up
// move it swings centimetres past its target. The session holds the pen
// above the next stroke until the swing has died (PlanningConfig
// settle_distance), so that the pen comes down at the stroke's first point
// and not out of its swing, which throws it onto the paper at 18-20 N.
struct TorqueCross {
  double largest_force = 0.0;  // N, true
  double settle_wait = 0.0;    // s
  int settle_timeouts = 0;
};

TorqueCross drawTheTorqueCross(double settle_distance) {
  Scenario scenario = loadScenario(std::string(BAXTER_SOURCE_DIR) + "/scenarios/thesis/cross_torque.yaml");
  scenario.planning.settle_distance = settle_distance;
  MujocoTwin twin(scenario.twin);
  const DrawingRunResult run = runDrawing(scenario, planScenario(scenario), twinSetup(twin, twin));
  EXPECT_TRUE(run.session.completed) << run.session.stop_reason;
  TorqueCross figures;
  for (const SessionTick& tick : run.session.log) {
    figures.largest_force = std::max(figures.largest_force, tick.true_force);
  }
  figures.settle_wait = run.session.settle_wait_s;
  figures.settle_timeouts = run.session.settle_timeouts;
  EXPECT_EQ(run.metrics.value("settle_wait_s", -1.0), figures.settle_wait);
  return figures;
}

TEST(DrawingRun, TheTorqueArmWaitsAboveEachStrokeUntilItsSwingHasDied) {
  const TorqueCross held = drawTheTorqueCross(PlanningConfig{}.settle_distance);
  const TorqueCross unheld = drawTheTorqueCross(0.0);
  std::cout << "largest true pen force: " << held.largest_force << " N with the hold (" << held.settle_wait
            << " s of waits, " << held.settle_timeouts << " timed out), " << unheld.largest_force
            << " N without\n";
  EXPECT_LT(held.largest_force, 15.0);
  EXPECT_GT(unheld.largest_force, held.largest_force + 3.0);
  // Three holds (above the first stroke, above and at the landing height
  // of the second), each longer than the 0.1 s dwell, none timed out.
  EXPECT_GT(held.settle_wait, 0.5);
  EXPECT_EQ(held.settle_timeouts, 0);
  EXPECT_EQ(unheld.settle_wait, 0.0);
}

}  // namespace
}  // namespace baxter
