// Baxter's behaviour as the twin plays it: position mode accuracy and
// compliance, the speed ratio, velocity mode, torque mode on the robot's own
// gravity compensation, limits, and the end-point wrench estimate.
#include <gtest/gtest.h>

#include <iostream>

#include "twin_motion.h"

namespace baxter {
namespace {

constexpr double kDegree = M_PI / 180.0;

JointVector rightPosition(MujocoTwin& twin) {
  RobotState state;
  twin.read(state);
  return state.right.position;
}

TEST(Twin, PositionStepSettlesAndHoldsWithinHalfADegree) {
  MujocoTwin twin{TwinConfig{}};
  JointVector target = rightPosition(twin);
  target += (JointVector() << 0.1, 0.1, -0.1, -0.1, 0.1, 0.1, 0.2).finished();
  twin.setPositionSpeedRatio(ArmSide::kRight, 1.0);
  double worst_after_settling = 0;
  for (int t = 0; t < 1500; ++t) {
    twin.write(ArmSide::kRight, {CommandMode::kPosition, target});
    twin.waitForNextTick();
    if (t >= 500) worst_after_settling = std::max(worst_after_settling, (target - rightPosition(twin)).cwiseAbs().maxCoeff());
  }
  std::cout << "largest joint error from 1 s to 3 s after the step: " << worst_after_settling / kDegree << " deg\n";
  EXPECT_LT(worst_after_settling, 0.5 * kDegree);
}

TEST(Twin, PositionModeLagsAndGivesUnderLoad) {
  MujocoTwin twin{TwinConfig{}};
  const JointVector hold = rightPosition(twin);
  const Eigen::Vector3d start = twin.truePenTip();
  mjModel* m = twin.scene().model();
  mjData* d = twin.scene().data();
  const int pen_site = mujocoId(m, mjOBJ_SITE, "right_pen_tip");
  double largest = 0;
  for (int t = 0; t < 250; ++t) {
    // A 10 N push down on the pen tip, as a hand would give it.
    mju_zero(d->qfrc_applied, m->nv);
    const mjtNum force[3] = {0, 0, -10}, torque[3] = {0, 0, 0};
    mj_applyFT(m, d, force, torque, d->site_xpos + 3 * pen_site, m->site_bodyid[pen_site], d->qfrc_applied);
    twin.write(ArmSide::kRight, {CommandMode::kPosition, hold});
    twin.waitForNextTick();
    largest = std::max(largest, (twin.truePenTip() - start).norm());
  }
  std::cout << "pen tip gives " << largest * 1000 << " mm under a 10 N push in position mode\n";
  EXPECT_GT(largest, 0.001);  // a stiff industrial arm would give far less
  EXPECT_LT(largest, 0.03);   // but it still holds
}

TEST(Twin, TheSpeedRatioLimitsPositionMoves) {
  MujocoTwin twin{TwinConfig{}};
  const JointVector start = rightPosition(twin);
  JointVector target = start;
  target[0] += 0.4;
  // Baxter's default ratio 0.3 of 1.5 rad/s: 0.45 rad/s.
  for (int t = 0; t < 250; ++t) {
    twin.write(ArmSide::kRight, {CommandMode::kPosition, target});
    twin.waitForNextTick();
  }
  const double moved = rightPosition(twin)[0] - start[0];
  EXPECT_GT(moved, 0.45 * 0.5 * 0.8);
  EXPECT_LT(moved, 0.45 * 0.5 * 1.1);
}

TEST(Twin, VelocityModeFollowsTheCommandedVelocity) {
  MujocoTwin twin{TwinConfig{}};
  const JointVector start = rightPosition(twin);
  JointVector velocity = JointVector::Zero();
  velocity[6] = 0.3;
  velocity[0] = -0.1;
  for (int t = 0; t < 500; ++t) {
    twin.write(ArmSide::kRight, {CommandMode::kVelocity, velocity});
    twin.waitForNextTick();
  }
  const JointVector moved = rightPosition(twin) - start;
  EXPECT_NEAR(moved[6], 0.3, 0.03);
  EXPECT_NEAR(moved[0], -0.1, 0.01);
  EXPECT_LT(moved.segment<5>(1).cwiseAbs().maxCoeff(), 1 * kDegree);
}

TEST(Twin, VelocityCommandsAreClampedToTheJointSpeedLimit) {
  MujocoTwin twin{TwinConfig{}};
  const JointVector start = rightPosition(twin);
  JointVector velocity = JointVector::Zero();
  velocity[6] = 40.0;  // w2's limit is 4 rad/s
  for (int t = 0; t < 100; ++t) {
    twin.write(ArmSide::kRight, {CommandMode::kVelocity, velocity});
    twin.waitForNextTick();
  }
  EXPECT_LT(rightPosition(twin)[6] - start[6], 4.0 * 0.2 * 1.05);
}

TEST(Twin, TorqueModeWithZeroCommandHoldsOnGravityCompensation) {
  MujocoTwin twin{TwinConfig{}};  // gravity model 4 % wrong, as the robot's is
  const Eigen::Vector3d start = twin.truePenTip();
  for (int t = 0; t < 1000; ++t) {
    twin.write(ArmSide::kRight, {CommandMode::kTorque, JointVector::Zero()});
    twin.waitForNextTick();
  }
  const double drift = (twin.truePenTip() - start).norm();
  std::cout << "pen tip drift after 2 s in torque mode with zero command: " << drift * 1000 << " mm\n";
  EXPECT_LT(drift, 0.01);
}

TEST(Twin, TorqueModeWithoutGravityModelErrorAndFrictionStillHolds) {
  TwinConfig config;
  config.perturbations.gravity_model_mass_error = 0.0;
  config.actuators.motor_friction.fill(0.0);
  MujocoTwin twin{config};
  const Eigen::Vector3d start = twin.truePenTip();
  for (int t = 0; t < 1000; ++t) {
    twin.write(ArmSide::kRight, {CommandMode::kTorque, JointVector::Zero()});
    twin.waitForNextTick();
  }
  EXPECT_LT((twin.truePenTip() - start).norm(), 0.001) << "the compensation itself, not friction, holds the arm";
}

TEST(Twin, TorqueCommandsAreClampedToTheEffortLimits) {
  MujocoTwin twin{TwinConfig{}};
  JointVector torque = JointVector::Zero();
  torque[4] = 500;  // w0: 15 N·m at most
  twin.write(ArmSide::kRight, {CommandMode::kTorque, torque});
  twin.waitForNextTick();
  const mjModel* m = twin.scene().model();
  const mjData* d = twin.scene().data();
  const int actuator = mujocoId(m, mjOBJ_ACTUATOR, "right_w0");
  // The motor torque is the user's (clamped) torque plus gravity compensation.
  const double gravity = twin.internalModel(ArmSide::kRight).gravityTorques(rightPosition(twin))[4];
  EXPECT_LT(d->ctrl[actuator], 15.0 + std::abs(gravity) + 3.0);
}

TEST(Twin, EndpointWrenchIsEstimatedFromTheEffortsLikeBaxters) {
  for (const double mass_error : {0.0, 0.04}) {
    TwinConfig config;
    config.perturbations.gravity_model_mass_error = mass_error;
    config.perturbations.effort_noise_sigma = 0.0;
    MujocoTwin twin{config};
    mjModel* m = twin.scene().model();
    mjData* d = twin.scene().data();
    const int pen_site = mujocoId(m, mjOBJ_SITE, "right_pen_tip");
    const JointVector hold = rightPosition(twin);
    RobotState state;
    for (int t = 0; t < 750; ++t) {
      mju_zero(d->qfrc_applied, m->nv);
      const mjtNum force[3] = {0, 0, -8}, torque[3] = {0, 0, 0};
      mj_applyFT(m, d, force, torque, d->site_xpos + 3 * pen_site, m->site_bodyid[pen_site], d->qfrc_applied);
      twin.write(ArmSide::kRight, {CommandMode::kPosition, hold});
      twin.waitForNextTick();
    }
    twin.read(state);
    const Eigen::Vector3d estimate = state.endpoint.wrench.head<3>();
    std::cout << "mass error " << mass_error << ": 8 N down on the pen tip estimated as " << estimate.transpose()
              << " N\n";
    if (mass_error == 0.0) {
      EXPECT_LT((estimate - Eigen::Vector3d(0, 0, -8)).norm(), 1.0);
    } else {
      // The wrong gravity model shows in the estimate, as on the robot.
      const double error = (estimate - Eigen::Vector3d(0, 0, -8)).norm();
      EXPECT_GT(error, 0.1);
      EXPECT_LT(error, 3.0);
    }
  }
}

}  // namespace
}  // namespace baxter
