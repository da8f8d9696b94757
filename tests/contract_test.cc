// The backend contract, run against every backend that was built (today the
// MuJoCo twin): units, sizes, tick timing, modes, the command timeout.
#include <gtest/gtest.h>

#include <functional>
#include <memory>

#include "model/model_files.h"
#include "model/robot_model.h"
#include "mujoco_twin.h"

namespace baxter {
namespace {

struct BackendFactory {
  std::string name;
  std::function<std::unique_ptr<RobotBackend>()> make;
};

std::vector<BackendFactory> builtBackends() {
  return {{"mujoco_twin", [] { return std::make_unique<MujocoTwin>(TwinConfig{}); }}};
}

class Contract : public ::testing::TestWithParam<BackendFactory> {
 protected:
  void SetUp() override { backend_ = GetParam().make(); }
  // Sends hold commands for both arms for a number of ticks.
  void hold(int ticks) {
    RobotState state;
    backend_->read(state);
    for (int t = 0; t < ticks; ++t) {
      backend_->write(ArmSide::kLeft, {CommandMode::kPosition, state.left.position});
      backend_->write(ArmSide::kRight, {CommandMode::kPosition, state.right.position});
      backend_->waitForNextTick();
    }
  }
  std::unique_ptr<RobotBackend> backend_;
};

TEST_P(Contract, StateIsInSiUnitsAndInsideTheJointLimits) {
  RobotState state;
  backend_->read(state);
  EXPECT_TRUE(state.enabled);
  const RobotModel robot = RobotModel::fromUrdfFile(defaultUrdfPath());
  for (const ArmSide side : {ArmSide::kLeft, ArmSide::kRight}) {
    const ArmChain chain = robot.armChain("base", std::string(sideName(side)) + "_hand");
    const ArmJointState& arm = state.arm(side);
    for (int i = 0; i < kArmJoints; ++i) {
      EXPECT_GE(arm.position[i], chain.joint(i).lower_limit);
      EXPECT_LE(arm.position[i], chain.joint(i).upper_limit);
      EXPECT_LT(std::abs(arm.velocity[i]), 0.05) << "at rest at the start";
      EXPECT_LT(std::abs(arm.effort[i]), 100.0) << "N·m, a spring torque";
    }
    // Holding the arm up takes shoulder torque: efforts are in N·m, not 0.
    EXPECT_GT(std::abs(arm.effort[1]), 5.0);
  }
  const Eigen::Matrix3d r = state.endpoint.pose.linear();
  EXPECT_LT((r * r.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-9);
  // The pen tip is in front of the robot, within an arm's reach (m).
  EXPECT_GT(state.endpoint.pose.translation().x(), 0.2);
  EXPECT_LT(state.endpoint.pose.translation().norm(), 1.5);
}

TEST_P(Contract, EachTickAdvancesTimeByTheControlPeriod) {
  EXPECT_DOUBLE_EQ(backend_->controlPeriod(), 0.002);
  const double start = backend_->time();
  hold(250);
  EXPECT_NEAR(backend_->time() - start, 250 * 0.002, 1e-9);
  RobotState state;
  backend_->read(state);
  EXPECT_DOUBLE_EQ(state.time, backend_->time());
}

TEST_P(Contract, CameraFramesHaveTheReportedSizeAndIntrinsics) {
  CameraFrame frame;
  ASSERT_TRUE(backend_->grabLeftHandImage(frame));
  EXPECT_EQ(frame.image.type(), CV_8UC3);
  EXPECT_EQ(frame.image.cols, frame.intrinsics.width);
  EXPECT_EQ(frame.image.rows, frame.intrinsics.height);
  EXPECT_EQ(frame.intrinsics.width, 640);
  EXPECT_EQ(frame.intrinsics.height, 400);
  EXPECT_NEAR(frame.intrinsics.fx, 403.15, 1e-9);
  EXPECT_NEAR(frame.intrinsics.fy, 403.941, 1e-9);
  EXPECT_DOUBLE_EQ(frame.time, backend_->time());
}

TEST_P(Contract, TheModeFollowsTheCommands) {
  RobotState state;
  backend_->read(state);
  EXPECT_EQ(state.right_mode, CommandMode::kPosition);
  const CommandMode modes[] = {CommandMode::kVelocity, CommandMode::kTorque, CommandMode::kRawPosition,
                               CommandMode::kPosition};
  for (const CommandMode mode : modes) {
    ArmCommand command{mode, JointVector::Zero()};
    if (mode == CommandMode::kPosition || mode == CommandMode::kRawPosition)
      command.values = state.right.position;
    for (int t = 0; t < 10; ++t) {
      backend_->write(ArmSide::kRight, command);
      backend_->waitForNextTick();
    }
    RobotState now;
    backend_->read(now);
    EXPECT_EQ(now.right_mode, mode) << modeName(mode);
    EXPECT_EQ(now.left_mode, CommandMode::kPosition);
  }
}

TEST_P(Contract, WithoutCommandsForTheTimeoutTheArmHoldsInPositionMode) {
  RobotState state;
  backend_->read(state);
  JointVector velocity = JointVector::Zero();
  velocity[6] = 0.5;  // rad/s on w2
  for (int t = 0; t < 50; ++t) {
    backend_->write(ArmSide::kRight, {CommandMode::kVelocity, velocity});
    backend_->waitForNextTick();
  }
  for (int t = 0; t < 90; ++t) backend_->waitForNextTick();  // 0.18 s of silence
  RobotState before;
  backend_->read(before);
  EXPECT_EQ(before.right_mode, CommandMode::kVelocity) << "no timeout before 0.2 s";
  for (int t = 0; t < 20; ++t) backend_->waitForNextTick();  // past 0.2 s
  RobotState after;
  backend_->read(after);
  EXPECT_EQ(after.right_mode, CommandMode::kPosition);
  for (int t = 0; t < 250; ++t) backend_->waitForNextTick();
  RobotState later;
  backend_->read(later);
  EXPECT_LT((later.right.position - after.right.position).cwiseAbs().maxCoeff(), 0.5 * M_PI / 180)
      << "the arm holds where it was when the timeout struck";
}

TEST_P(Contract, CommandsWithNonFiniteValuesAreIgnored) {
  RobotState state;
  backend_->read(state);
  JointVector bad = state.right.position;
  bad[2] = std::nan("");
  for (int t = 0; t < 50; ++t) {
    backend_->write(ArmSide::kRight, {CommandMode::kPosition, bad});
    backend_->waitForNextTick();
  }
  RobotState after;
  backend_->read(after);
  EXPECT_TRUE(after.right.position.allFinite());
  EXPECT_LT((after.right.position - state.right.position).cwiseAbs().maxCoeff(), 0.01);
}

INSTANTIATE_TEST_SUITE_P(Backends, Contract, ::testing::ValuesIn(builtBackends()),
                         [](const ::testing::TestParamInfo<BackendFactory>& info) {
                           return info.param.name;
                         });

}  // namespace
}  // namespace baxter
