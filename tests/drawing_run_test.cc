// The core's one drawing run (session/drawing_run.h) on the twin, as every
// program runs it: the scenario's settings reach the robot through the real
// session loop, not through a copy of it in a test rig.
#include <gtest/gtest.h>

#include <vector>

#include "mujoco_twin.h"
#include "scenario/scenario.h"
#include "session/drawing_run.h"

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
  double time() const override { return twin_.time(); }
  void waitForNextTick() override { twin_.waitForNextTick(); }
  double controlPeriod() const override { return twin_.controlPeriod(); }
  std::string description() const override { return twin_.description(); }

  std::vector<double> ratio_of_commands;

 private:
  MujocoTwin& twin_;
  double ratio_ = -1.0;  // none set yet
};

TEST(DrawingRun, TheScenariosSpeedRatioIsWhatThePositionControlledRobotReceives) {
  Scenario scenario =
      loadScenario(std::string(BAXTER_SOURCE_DIR) + "/scenarios/thesis/circle_mark_position.yaml");
  scenario.controller.position.speed_ratio = 0.4;
  MujocoTwin twin(scenario.twin);
  RecordingBackend robot(twin);
  DrawingRunSetup setup;
  setup.robot = &robot;
  setup.model = &twin.scene().robot();
  setup.poses = &twin.scene().poses();
  setup.truth = &twin;
  StrokePlan plan = planScenario(scenario);
  const size_t samples = plan.trajectory.samples.size();
  const DrawingRunResult run = runDrawing(scenario, std::move(plan), setup);
  ASSERT_TRUE(run.session.completed) << run.session.stop_reason;
  size_t at_scenario_ratio = 0;
  for (double ratio : robot.ratio_of_commands) at_scenario_ratio += ratio == 0.4;
  // Every tick of the drawing went out at the scenario's ratio, and the
  // moves between phases at their own (1).
  EXPECT_EQ(at_scenario_ratio, samples);
  EXPECT_GT(robot.ratio_of_commands.size(), samples);
  EXPECT_EQ(robot.ratio_of_commands.back(), 1.0);
  EXPECT_EQ(run.metrics.value("backend", std::string()), twin.description());
  EXPECT_TRUE(run.metrics.contains("plane_position_error_mm"));  // the truth was used
}

}  // namespace
}  // namespace baxter
