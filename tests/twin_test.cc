// Baxter's behaviour as the twin plays it: position mode accuracy and
// compliance, the speed ratio, velocity mode, torque mode on the robot's own
// gravity compensation, limits, and the end-point wrench estimate.
#include <gtest/gtest.h>

#include <iostream>
#include <opencv2/imgproc.hpp>

#include "test_support.h"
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
    if (t >= 500)
      worst_after_settling =
          std::max(worst_after_settling, (target - rightPosition(twin)).cwiseAbs().maxCoeff());
  }
  std::cout << "largest joint error from 1 s to 3 s after the step: " << worst_after_settling / kDegree
            << " deg\n";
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

TEST(Twin, VelocityModeLagsTheCommandByItsTimeConstant) {
  // A step of 0.3 rad/s on w2 through a first-order lag of 0.1 s: the
  // position after T is 0.3 (T - 0.1 (1 - exp(-T / 0.1))): 11 mrad after
  // 0.1 s (30 without the lag), 0.27 rad after 1 s, a shift of 0.1 s.
  TwinConfig config;
  config.gains.velocity_mode_time_constant = 0.1;
  MujocoTwin twin{config};
  const double start = rightPosition(twin)[6];
  JointVector velocity = JointVector::Zero();
  velocity[6] = 0.3;
  double after_tenth = 0.0;
  for (int t = 1; t <= 500; ++t) {
    twin.write(ArmSide::kRight, {CommandMode::kVelocity, velocity});
    twin.waitForNextTick();
    if (t == 50) after_tenth = rightPosition(twin)[6] - start;
  }
  const double after_second = rightPosition(twin)[6] - start;
  std::cout << "velocity lag 0.1 s: w2 moved " << after_tenth * 1000 << " mrad after 0.1 s, "
            << after_second * 1000 << " mrad after 1 s\n";
  EXPECT_NEAR(after_tenth, 0.3 * 0.1 * std::exp(-1.0), 0.005);
  EXPECT_NEAR(after_second, 0.3 * (1.0 - 0.1), 0.01);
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

TEST(Twin, AVelocityCommandAboveTheLimitMovesTheJointAtItsLimitWithoutRunningPastIt) {
  // Left s0, s1, e0, e1 asked for 5 rad/s, one at a time: each is held to its
  // 1.5 rad/s limit, and the link, lagging its reference at the start, does
  // not run above it by more than 10 % to catch up (by a third without the
  // reference's lead limit).
  for (int j = 0; j < 4; ++j) {
    MujocoTwin twin{TwinConfig{}};
    RobotState state;
    twin.read(state);
    JointVector velocity = JointVector::Zero();
    velocity[j] = state.left.position[j] > 0 ? -5.0 : 5.0;
    double peak = 0.0, sum = 0.0;
    int samples = 0;
    for (int t = 0; t < 250; ++t) {
      twin.write(ArmSide::kLeft, {CommandMode::kVelocity, velocity});
      twin.waitForNextTick();
      twin.read(state);
      const double speed = std::abs(state.left.velocity[j]);
      peak = std::max(peak, speed);
      if (t >= 100) {
        sum += speed;
        ++samples;
      }
    }
    std::cout << "left joint " << j << " asked for 5 rad/s: " << sum / samples << " rad/s after 0.2 s, peak "
              << peak << "\n";
    EXPECT_NEAR(sum / samples, 1.5, 0.05) << "joint " << j;
    EXPECT_LT(peak, 1.5 * 1.1) << "joint " << j;
  }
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
  EXPECT_LT((twin.truePenTip() - start).norm(), 0.001)
      << "the compensation itself, not friction, holds the arm";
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
    std::cout << "mass error " << mass_error << ": 8 N down on the pen tip estimated as "
              << estimate.transpose() << " N\n";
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

namespace baxter {
namespace {

// Centroids of the four dots in a frame (dark compact blobs of dot size).
std::vector<Eigen::Vector2d> dotCentroids(const cv::Mat& bgr) { return test::darkBlobs(bgr, 20, 400); }

Eigen::Vector2d nearestDot(const std::vector<Eigen::Vector2d>& dots, const Eigen::Vector2d& p) {
  Eigen::Vector2d best = dots.front();
  for (const Eigen::Vector2d& d : dots) {
    if ((d - p).norm() < (best - p).norm()) best = d;
  }
  return best;
}

TEST(TwinCamera, AMountingErrorMovesThePictureAsTheTrueCameraPoseSays) {
  TwinConfig config;
  config.perturbations.camera_rotation_deg = Eigen::Vector3d(1.0, 0.0, 0.0);  // 1° about camera x
  config.perturbations.camera_offset_mm = Eigen::Vector3d(3.0, 0.0, 0.0);
  MujocoTwin twin{config};
  CameraFrame frame;
  twin.grabLeftHandImage(frame);
  const std::vector<Eigen::Vector2d> dots = dotCentroids(frame.image);
  ASSERT_EQ(dots.size(), 4u);
  RobotState state;
  twin.read(state);
  const Eigen::Isometry3d rMc =
      twin.scene().robot().armChain("base", "left_hand_camera").tipPose(state.left.position);
  Eigen::Isometry3d error = Eigen::Isometry3d::Identity();
  error.linear() = Eigen::AngleAxisd(M_PI / 180, Eigen::Vector3d::UnitX()).toRotationMatrix();
  error.translation() = Eigen::Vector3d(0.003, 0, 0);
  for (const Eigen::Vector3d& dot : config.scene.sheet.dotCenters()) {
    const Eigen::Vector3d in_sheet = twin.trueSheetPose() * dot;
    const Eigen::Vector2d believed = frame.intrinsics.project(rMc.inverse() * in_sheet);
    const Eigen::Vector2d truth = frame.intrinsics.project((rMc * error).inverse() * in_sheet);
    const Eigen::Vector2d seen = nearestDot(dots, truth);
    EXPECT_LT((seen - truth).norm(), 1.0);
    EXPECT_GT((seen - believed).norm(), 5.0) << "1° of mounting error is about 7 px";
  }
}

TEST(TwinCamera, IntrinsicsErrorChangesThePictureButNotTheReportedIntrinsics) {
  TwinConfig config;
  config.perturbations.focal_length_scale = 1.03;
  config.perturbations.principal_point_shift_x = 6.0;
  MujocoTwin twin{config};
  CameraFrame frame;
  twin.grabLeftHandImage(frame);
  EXPECT_DOUBLE_EQ(frame.intrinsics.fx, config.scene.left_hand_camera.fx);
  EXPECT_DOUBLE_EQ(frame.intrinsics.cx, config.scene.left_hand_camera.cx);
  CameraIntrinsics truth = config.scene.left_hand_camera;
  truth.fx *= 1.03;
  truth.fy *= 1.03;
  truth.cx += 6.0;
  RobotState state;
  twin.read(state);
  const Eigen::Isometry3d cMr =
      twin.scene().robot().armChain("base", "left_hand_camera").tipPose(state.left.position).inverse();
  const std::vector<Eigen::Vector2d> dots = dotCentroids(frame.image);
  ASSERT_EQ(dots.size(), 4u);
  for (const Eigen::Vector3d& dot : config.scene.sheet.dotCenters()) {
    const Eigen::Vector2d expected = truth.project(cMr * twin.trueSheetPose() * dot);
    EXPECT_LT((nearestDot(dots, expected) - expected).norm(), 1.0);
  }
}

TEST(TwinCamera, NoiseBlurAndExposureAreSeeded) {
  TwinConfig clean;
  TwinConfig effects = clean;
  effects.camera_effects.noise_sigma = 4.0;
  effects.camera_effects.blur_sigma = 0.8;
  effects.camera_effects.exposure = 0.8;
  effects.seed = 5;
  MujocoTwin a{clean}, b{effects}, c{effects};
  TwinConfig other = effects;
  other.seed = 6;
  MujocoTwin d{other};
  CameraFrame fa, fb, fc, fd;
  a.grabLeftHandImage(fa);
  b.grabLeftHandImage(fb);
  c.grabLeftHandImage(fc);
  d.grabLeftHandImage(fd);
  EXPECT_LT(cv::mean(fb.image)[0], cv::mean(fa.image)[0] * 0.9) << "exposure 0.8 darkens";
  EXPECT_EQ(cv::norm(fb.image, fc.image, cv::NORM_INF), 0.0) << "same seed, same picture";
  EXPECT_GT(cv::norm(fb.image, fd.image, cv::NORM_INF), 0.0) << "another seed, other noise";
}

TEST(TwinPerturbation, StifferSpringsGiveLessUnderLoad) {
  auto giveUnderPush = [](double stiffness_scale) {
    TwinConfig config;
    config.perturbations.spring_stiffness_scale = stiffness_scale;
    MujocoTwin twin{config};
    RobotState state;
    twin.read(state);
    // Settle first: the robot's controller believes the nominal springs.
    for (int t = 0; t < 750; ++t) {
      twin.write(ArmSide::kRight, {CommandMode::kPosition, state.right.position});
      twin.waitForNextTick();
    }
    const Eigen::Vector3d start = twin.truePenTip();
    mjModel* m = twin.scene().model();
    mjData* d = twin.scene().data();
    const int site = mujocoId(m, mjOBJ_SITE, "right_pen_tip");
    double give = 0;
    for (int t = 0; t < 1000; ++t) {
      mju_zero(d->qfrc_applied, m->nv);
      const mjtNum force[3] = {10, 0, 0}, torque[3] = {0, 0, 0};
      mj_applyFT(m, d, force, torque, d->site_xpos + 3 * site, m->site_bodyid[site], d->qfrc_applied);
      twin.write(ArmSide::kRight, {CommandMode::kPosition, state.right.position});
      twin.waitForNextTick();
      if (t >= 500) give += (twin.truePenTip() - start).norm() / 500;  // the settled half
    }
    return give;
  };
  // The motor's position loop is in series with the spring: twice the
  // spring stiffness takes about a third off the give.
  const double nominal = giveUnderPush(1.0), stiffer = giveUnderPush(2.0);
  std::cout << "10 N push: " << nominal * 1000 << " mm with nominal springs, " << stiffer * 1000
            << " mm with springs twice as stiff\n";
  EXPECT_LT(stiffer, 0.8 * nominal);
}

TEST(TwinConfigErrors, NameTheFieldAndTheValue) {
  TwinConfig config;
  config.control_period = 0.0025;
  try {
    MujocoTwin twin{config};
    FAIL() << "no error for a control period of 2.5 physics steps";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("control_period"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("0.0025"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace baxter

namespace baxter {
namespace {

// Pixels of the pen's dark blue within radius px of a point.
int bluePixelsNear(const cv::Mat& bgr, const Eigen::Vector2d& point, double radius) {
  int count = 0;
  for (int r = 0; r < bgr.rows; ++r) {
    for (int c = 0; c < bgr.cols; ++c) {
      if ((Eigen::Vector2d(c, r) - point).norm() > radius) continue;
      const cv::Vec3b p = bgr.at<cv::Vec3b>(r, c);
      if (p[0] > p[2] + 40) ++count;
    }
  }
  return count;
}

TEST(TwinCamera, EachOfBaxtersThreeCamerasRendersFromItsOwnLinkInItsOwnMode) {
  MujocoTwin twin{TwinConfig{}};
  twin.setCameraResolution(TwinCamera::kRightHand, 640, 400);
  twin.setCameraResolution(TwinCamera::kHead, 1280, 800);
  const CameraFrame left = twin.cameraImage(TwinCamera::kLeftHand);
  const CameraFrame right = twin.cameraImage(TwinCamera::kRightHand);
  const CameraFrame head = twin.cameraImage(TwinCamera::kHead);
  EXPECT_EQ(right.image.size(), cv::Size(640, 400));
  EXPECT_EQ(head.image.size(), cv::Size(1280, 800));
  EXPECT_EQ(head.intrinsics.fx, 410.0);
  // The right hand camera looks along the pen: the pen tip, projected
  // through the URDF's right_hand_camera frame, is drawn where it should be.
  RobotState state;
  twin.read(state);
  const ArmChain chain = twin.scene().robot().armChain("base", "right_hand_camera");
  const Eigen::Vector3d tip = chain.tipPose(state.right.position).inverse() * twin.truePenTip();
  ASSERT_GT(tip.z(), 0.0);
  const Eigen::Vector2d pixel = right.intrinsics.project(tip);
  ASSERT_TRUE(right.intrinsics.contains(pixel)) << pixel.transpose();
  EXPECT_GT(bluePixelsNear(right.image, pixel, 12), 100) << "pen tip expected at " << pixel.transpose();
  // Another window of the same camera: its picture follows.
  twin.setCameraResolution(TwinCamera::kRightHand, 320, 200);
  EXPECT_EQ(twin.cameraImage(TwinCamera::kRightHand).image.size(), cv::Size(320, 200));
  EXPECT_THROW(twin.setCameraResolution(TwinCamera::kHead, 1000, 700), std::runtime_error);
  // Three different views: no camera renders another's picture.
  cv::Mat left_small, head_small;
  cv::resize(head.image, head_small, left.image.size());
  EXPECT_GT(cv::norm(left.image, right.image, cv::NORM_L1), 1e6);
  EXPECT_GT(cv::norm(left.image, head_small, cv::NORM_L1), 1e6);
}

}  // namespace
}  // namespace baxter

namespace baxter {
namespace {

TEST(Twin, AnUnpoweredArmSinksUnderGravityAndPoweredAgainHoldsWhereItIs) {
  MujocoTwin twin{TwinConfig{}};
  RobotState state;
  twin.read(state);
  const JointVector left_start = state.left.position;
  const double camera_start =
      twin.scene().robot().armChain("base", "left_hand_camera").tipPose(left_start).translation().z();
  twin.setArmPowered(ArmSide::kLeft, false);
  EXPECT_FALSE(twin.armPowered(ArmSide::kLeft));
  double after_tenth = 0;
  for (int t = 1; t <= 1500; ++t) {
    twin.write(ArmSide::kLeft, {CommandMode::kPosition, left_start});  // ignored: no power
    twin.waitForNextTick();
    if (t == 50) {
      twin.read(state);
      after_tenth = (state.left.position - left_start).norm();
    }
  }
  twin.read(state);
  const JointVector sunk = state.left.position;
  const double camera_sunk =
      twin.scene().robot().armChain("base", "left_hand_camera").tipPose(sunk).translation().z();
  std::cout << "unpowered left arm: " << after_tenth << " rad after 0.1 s, " << (sunk - left_start).norm()
            << " rad after 3 s, the hand camera " << (camera_start - camera_sunk) * 1000 << " mm lower, at "
            << state.left.velocity.norm() << " rad/s\n";
  EXPECT_GT(camera_start - camera_sunk, 0.1);  // it sinks
  EXPECT_GT(after_tenth, 0.002);
  EXPECT_TRUE(sunk.allFinite());
  twin.setArmPowered(ArmSide::kLeft, true);
  for (int t = 0; t < 500; ++t) twin.waitForNextTick();
  twin.read(state);
  EXPECT_LT((state.left.position - sunk).cwiseAbs().maxCoeff(), 2 * kDegree);
  // Powered, it takes commands again.
  JointVector target = state.left.position;
  target[0] += 0.1;
  for (int t = 0; t < 750; ++t) {
    twin.write(ArmSide::kLeft, {CommandMode::kPosition, target});
    twin.waitForNextTick();
  }
  twin.read(state);
  EXPECT_NEAR(state.left.position[0], target[0], 0.5 * kDegree);
}

}  // namespace
}  // namespace baxter

namespace baxter {
namespace {

TEST(Twin, JointPositionsAreReadInTheStepsOfBaxtersEncoders) {
  const double step = 2.0 * M_PI / 16384.0;
  MujocoTwin twin{TwinConfig{}};
  RobotState state;
  twin.read(state);
  const JointVector truth = twin.scene().armPositions("right");
  for (int j = 0; j < kArmJoints; ++j) {
    const double steps = state.right.position[j] / step;
    EXPECT_NEAR(steps, std::round(steps), 1e-6) << "joint " << j;
    EXPECT_LE(std::abs(state.right.position[j] - truth[j]), step / 2 + 1e-12) << "joint " << j;
  }
  TwinConfig exact;
  exact.perturbations.position_resolution = 0.0;
  MujocoTwin exact_twin{exact};
  exact_twin.read(state);
  EXPECT_EQ(state.right.position, exact_twin.scene().armPositions("right"));
}

}  // namespace
}  // namespace baxter

namespace baxter {
namespace {

// The encoders' calibration error (perturbations.joint_offset_mrad): each
// joint reads its true position plus an offset drawn from the seed, and
// Baxter's joint loops servo on those readings, so that a held position
// command is read back as commanded with the true joints off by the
// offsets.
TEST(Twin, JointOffsetsAreReadAndServoedOnAsBaxtersOwnLoopsWould) {
  TwinConfig config;
  config.perturbations.position_resolution = 0.0;
  config.perturbations.joint_offset_mrad = 5.0;
  MujocoTwin twin{config};
  const JointVector target = rightPosition(twin);
  for (int t = 0; t < 1500; ++t) {
    twin.write(ArmSide::kRight, {CommandMode::kPosition, target});
    twin.waitForNextTick();
  }
  const JointVector offset = rightPosition(twin) - twin.scene().armPositions("right");
  EXPECT_LE(offset.cwiseAbs().maxCoeff(), 0.005 + 1e-12);
  EXPECT_GT(offset.cwiseAbs().maxCoeff(), 0.001) << "drawn offsets, not zero";
  EXPECT_LT((rightPosition(twin) - target).cwiseAbs().maxCoeff(), 0.002) << "held where commanded, as read";
  // The same seed draws the same offsets; without the perturbation none.
  MujocoTwin again{config};
  EXPECT_LT(((rightPosition(again) - again.scene().armPositions("right")) - offset).cwiseAbs().maxCoeff(),
            1e-9);
  config.perturbations.joint_offset_mrad = 0.0;
  MujocoTwin none{config};
  EXPECT_EQ(rightPosition(none), none.scene().armPositions("right"));
}

TEST(Twin, AnEmptySceneHasNothingForThePenToTouch) {
  TwinConfig config;
  config.workspace = false;
  MujocoTwin twin{config};
  EXPECT_LT(mj_name2id(twin.scene().model(), mjOBJ_GEOM, "table_top"), 0);
  EXPECT_LT(mj_name2id(twin.scene().model(), mjOBJ_GEOM, "paper"), 0);
  // The pen goes 3 cm below where the paper would be, touching nothing.
  RobotState state;
  twin.read(state);
  const JointVector below = test::penAt(twin, {0.0, 0.0}, -0.03, state.right.position);
  double largest_force = 0;
  test::moveRightArm(twin, below, 2.0, [&] { largest_force = std::max(largest_force, twin.truePenForce()); });
  test::holdFor(twin, 0.5);
  const double depth = (twin.trueSheetPose().inverse() * twin.truePenTip()).z();
  std::cout << "empty scene: the pen tip " << depth * 1000 << " mm beyond the paper's place\n";
  EXPECT_GT(depth, 0.02);
  EXPECT_EQ(largest_force, 0.0);
  EXPECT_TRUE(twin.contactTimeline().empty());
  EXPECT_THROW(twin.moveSheetInPlane({0.01, 0.0}, 0.0), std::logic_error);
  EXPECT_FALSE(twin.cameraImage(TwinCamera::kLeftHand).image.empty());
}

}  // namespace
}  // namespace baxter
