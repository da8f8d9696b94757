// Vision on pictures rendered by the twin: the sheet pose from the four dots
// over seeded sheet poses, a camera mounting error, hidden and missing dots.
#include <gtest/gtest.h>

#include <iostream>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "mujoco_twin.h"
#include "test_support.h"
#include "vision/lens_distortion.h"
#include "vision/sheet_estimation.h"
#include "vision/sheet_pose.h"

namespace baxter {
namespace {

double angleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

ArmChain cameraChain(const MujocoTwin& twin) {
  return twin.scene().robot().armChain("base", "left_hand_camera");
}

TEST(VisionPose, SeededSheetPosesAreEstimatedWithin2mmAndHalfADegree) {
  std::mt19937 rng(20161);
  std::uniform_real_distribution<double> shift(-0.05, 0.05), yaw(-M_PI / 6, M_PI / 6), unit(0.0, 1.0);
  double worst_position = 0, worst_angle = 0, worst_residual = 0;
  const int poses = 24;
  for (int trial = 0; trial < poses; ++trial) {
    TwinConfig config;
    SheetConfig& sheet = config.scene.sheet;
    sheet.center.x() += shift(rng);
    sheet.center.y() += shift(rng);
    sheet.yaw = yaw(rng);
    // A tilt of up to 15° about a random direction in the sheet plane.
    const double tilt = 15.0 * M_PI / 180 * std::sqrt(unit(rng)), direction = 2 * M_PI * unit(rng);
    sheet.tilt_about_x = tilt * std::cos(direction);
    sheet.tilt_about_y = tilt * std::sin(direction);
    sheet.restOnTable(config.scene.table.top_height);
    config.seed = trial + 1;
    MujocoTwin twin{config};
    SheetEstimate estimate;
    try {
      estimate = estimateSheetPose(twin, cameraChain(twin), config.scene.sheet);
    } catch (const std::runtime_error& e) {
      CameraFrame frame;
      twin.grabLeftHandImage(frame);
      const std::string picture =
          ::testing::TempDir() + "/vision_pose_trial_" + std::to_string(trial) + ".png";
      cv::imwrite(picture, frame.image);
      ADD_FAILURE() << "trial " << trial << ": " << e.what() << " (picture " << picture << ")";
      continue;
    }
    const Eigen::Isometry3d truth = twin.trueSheetPose();
    const double position = (estimate.rMo.translation() - truth.translation()).norm();
    const double angle = angleBetween(estimate.rMo.linear(), truth.linear());
    worst_position = std::max(worst_position, position);
    worst_angle = std::max(worst_angle, angle);
    worst_residual = std::max(worst_residual, estimate.residual_px);
    EXPECT_LT(position, 0.002) << "trial " << trial;
    EXPECT_LT(angle, 0.5 * M_PI / 180) << "trial " << trial;
  }
  std::cout << poses << " sheet poses: worst position error " << worst_position * 1000 << " mm, worst angle "
            << worst_angle * 180 / M_PI << " deg, worst residual " << worst_residual << " px\n";
}

TEST(VisionPose, AMountingErrorShowsAsTheErrorItImplies) {
  TwinConfig config;
  config.perturbations.camera_offset_mm = Eigen::Vector3d(4.0, -3.0, 6.0);
  config.perturbations.camera_rotation_deg = Eigen::Vector3d(1.0, -0.5, 0.8);
  MujocoTwin twin{config};
  const SheetEstimate estimate = estimateSheetPose(twin, cameraChain(twin), config.scene.sheet);
  // The robot believes the nominal camera pose rMc; the camera truly sits
  // at rMc · error, so it sees cMo = (rMc · error)^-1 rMo and the estimate
  // becomes rMc · error^-1 · rMc^-1 · rMo.
  const Eigen::Vector3d r = config.perturbations.camera_rotation_deg * M_PI / 180;
  Eigen::Isometry3d error = Eigen::Isometry3d::Identity();
  error.linear() = (Eigen::AngleAxisd(r.z(), Eigen::Vector3d::UnitZ()) *
                    Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY()) *
                    Eigen::AngleAxisd(r.x(), Eigen::Vector3d::UnitX()))
                       .toRotationMatrix();
  error.translation() = config.perturbations.camera_offset_mm / 1000;
  const Eigen::Isometry3d implied =
      estimate.rMc * error.inverse() * estimate.rMc.inverse() * twin.trueSheetPose();
  const double from_truth = (estimate.rMo.translation() - twin.trueSheetPose().translation()).norm();
  std::cout << "with the mounting error the estimate is " << from_truth * 1000 << " mm off the truth, "
            << (estimate.rMo.translation() - implied.translation()).norm() * 1000
            << " mm off what it implies\n";
  EXPECT_GT(from_truth, 0.005);
  EXPECT_LT((estimate.rMo.translation() - implied.translation()).norm(), 0.002);
  EXPECT_LT(angleBetween(estimate.rMo.linear(), implied.linear()), 0.5 * M_PI / 180);
}

// Paints a patch of the picture's background over a dot.
void coverDot(cv::Mat& image, const Eigen::Vector2d& dot) {
  cv::circle(image, cv::Point(cvRound(dot.x()), cvRound(dot.y())), 9, cv::Scalar(250, 250, 250), cv::FILLED);
}

TEST(VisionDot, TrackingRecoversAfterADotIsHiddenForAFewFrames) {
  MujocoTwin twin{TwinConfig{}};
  CameraFrame frame;
  twin.grabLeftHandImage(frame);
  DotTracker tracker;
  ASSERT_EQ(tracker.process(frame.image), 4) << tracker.lastProblem();
  const std::array<Eigen::Vector2d, 4> seen = tracker.dots();
  for (int i = 0; i < 3; ++i) {
    cv::Mat hidden = frame.image.clone();
    coverDot(hidden, seen[2]);
    EXPECT_LT(tracker.process(hidden), 4);
    EXPECT_FALSE(tracker.lastProblem().empty());
  }
  ASSERT_EQ(tracker.process(frame.image), 4) << tracker.lastProblem();
  for (int i = 0; i < 4; ++i) EXPECT_LT((tracker.dots()[i] - seen[i]).norm(), 0.2) << "dot " << i;
  // And it keeps tracking frame after frame.
  for (int i = 0; i < 5; ++i) EXPECT_EQ(tracker.process(frame.image), 4);
}

TEST(VisionDot, DotsAreOrderedClockwiseFromTheUpperLeft) {
  const std::array<Eigen::Vector2d, 4> shuffled = {Eigen::Vector2d(500, 300), Eigen::Vector2d(100, 90),
                                                   Eigen::Vector2d(110, 310), Eigen::Vector2d(520, 80)};
  const std::array<Eigen::Vector2d, 4> ordered = orderClockwiseFromUpperLeft(shuffled);
  EXPECT_EQ(ordered[0], shuffled[1]);  // upper-left
  EXPECT_EQ(ordered[1], shuffled[3]);  // upper-right
  EXPECT_EQ(ordered[2], shuffled[0]);  // lower-right
  EXPECT_EQ(ordered[3], shuffled[2]);  // lower-left
}

void expectClearFailure(MujocoTwin& twin, const std::string& what) {
  try {
    SheetEstimationConfig config;
    config.max_frames = 6;
    estimateSheetPose(twin, cameraChain(twin), twin.config().scene.sheet, config);
    FAIL() << "no error with " << what;
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    std::cout << what << ": " << message << "\n";
    EXPECT_NE(message.find("dots were not found in 6 hand camera pictures"), std::string::npos) << message;
  }
}

TEST(VisionDot, CoveredBlurredOrMissingDotsGiveAClearError) {
  {
    MujocoTwin twin{TwinConfig{}};
    // Paper over two dots.
    for (int i : {0, 2}) {
      const cv::Point2d p = twin.scene().paperPixel(twin.config().scene.sheet.dotCenters()[i].head<2>());
      cv::circle(twin.scene().paper(), p, 60, cv::Scalar(255, 255, 255), cv::FILLED);
    }
    twin.scene().paperChanged();
    expectClearFailure(twin, "two dots covered");
  }
  {
    TwinConfig config;
    config.camera_effects.blur_sigma = 12.0;
    MujocoTwin twin{config};
    expectClearFailure(twin, "a picture blurred beyond recovery");
  }
  {
    TwinConfig config;
    config.camera_effects.exposure = 0.05;  // all but black
    MujocoTwin twin{config};
    expectClearFailure(twin, "a black picture");
  }
}

TEST(VisionPose, ResidualIsSmallForExactIntrinsicsAndLargeForWrongOnes) {
  const SheetConfig sheet;
  const CameraIntrinsics camera;
  Eigen::Isometry3d cMo = Eigen::Isometry3d::Identity();
  cMo.linear() = Eigen::AngleAxisd(0.2, Eigen::Vector3d(1, 0.5, 0).normalized()).toRotationMatrix();
  cMo.translation() = Eigen::Vector3d(0.02, -0.01, 0.6);
  std::array<Eigen::Vector2d, 4> pixels;
  for (int i = 0; i < 4; ++i) pixels[i] = camera.project(cMo * sheet.dotCenters()[i]);
  SheetPoseEstimator estimator(sheet.dotCenters());
  const SheetPoseEstimate first = estimator.estimate(pixels, camera);
  ASSERT_TRUE(first.valid);
  EXPECT_TRUE(first.from_first_estimate);
  EXPECT_LT(first.residual_px, 1e-6);
  EXPECT_LT((first.cMo.translation() - cMo.translation()).norm(), 1e-6);
  // The next frame starts from the previous pose.
  const SheetPoseEstimate second = estimator.estimate(pixels, camera);
  EXPECT_FALSE(second.from_first_estimate);
  EXPECT_LT((second.cMo.translation() - cMo.translation()).norm(), 1e-6);
  // Five lost frames and it starts afresh.
  for (int i = 0; i < 5; ++i) estimator.dotsLost();
  EXPECT_TRUE(estimator.estimate(pixels, camera).from_first_estimate);
}

}  // namespace
}  // namespace baxter

#include "control/controller_factory.h"
#include "vision/haptic_sheet.h"

namespace baxter {
namespace {

TEST(VisionPose, TouchingThreeDotsBringsTheHeightErrorBelow2mm) {
  TwinConfig config;
  config.perturbations.camera_offset_mm = Eigen::Vector3d(4.0, -3.0, 6.0);
  config.perturbations.camera_rotation_deg = Eigen::Vector3d(1.5, -1.0, 0.8);
  MujocoTwin twin{config};
  const SheetEstimate visual = estimateSheetPose(twin, cameraChain(twin), config.scene.sheet);
  const Eigen::Isometry3d truth = twin.trueSheetPose();
  auto heightError = [&](const Eigen::Isometry3d& rMo) {
    return std::abs(truth.linear().col(2).dot(rMo.translation() - truth.translation()));
  };
  const ArmChain pen = twin.scene().robot().armChain("base", "right_pen_tip");
  ControllerConfig controller_config;
  controller_config.type = ControllerType::kVelocity;
  auto controller = makeController(controller_config, pen);
  const std::array<Eigen::Vector3d, 4> dots = config.scene.sheet.dotCenters();
  const std::array<Eigen::Vector3d, 3> believed = {visual.rMo * dots[0], visual.rMo * dots[1],
                                                   visual.rMo * dots[3]};
  RobotState state;
  twin.read(state);
  const TouchResult touch =
      touchThreePoints(twin, *controller, pen, believed, visual.rMo, state.left.position);
  const Eigen::Isometry3d refined = refineWithTouchedPlane(visual.rMo, touch.rMo);
  const double normal_error =
      std::acos(std::min(1.0, refined.linear().col(2).dot(truth.linear().col(2)))) * 180 / M_PI;
  std::cout << "height error: visual " << heightError(visual.rMo) * 1000 << " mm, touched and refined "
            << heightError(refined) * 1000 << " mm; normal error after touch " << normal_error << " deg\n";
  EXPECT_GT(heightError(visual.rMo), 0.004);
  EXPECT_LT(heightError(refined), 0.002);
  EXPECT_LT(normal_error, 0.5);

  // The thesis's reference: the three true dots touched (by hand there).
  const std::array<Eigen::Vector3d, 3> true_dots = {truth * dots[0], truth * dots[1], truth * dots[3]};
  const TouchResult reference =
      touchThreePoints(twin, *controller, pen, true_dots, visual.rMo, state.left.position);
  std::cout << "reference estimate: " << (reference.rMo.translation() - truth.translation()).norm() * 1000
            << " mm from the truth\n";
  EXPECT_LT((reference.rMo.translation() - truth.translation()).norm(), 0.002);
}

// A lens (plumb_bob, as camera_info states it): the picture drawn through it
// puts each point where OpenCV's lens model does, and taking the lens out
// again puts it back, to a fraction of a pixel, across the window.
TEST(LensDistortion, ThroughTheLensAndOutAgainEachPointIsWhereTheLensModelPutsIt) {
  const CameraIntrinsics k;  // the hand camera's 640x400 window
  const LensCoefficients wide{-0.3, 0.1, 0.002, -0.001, -0.015};
  cv::Mat pinhole(k.height, k.width, CV_8UC3, cv::Scalar(255, 255, 255));
  std::vector<cv::Point2d> places;
  for (int row = 0; row < 5; ++row)
    for (int col = 0; col < 7; ++col) places.emplace_back(40 + col * 93.0, 30 + row * 85.0);
  for (const cv::Point2d& p : places)
    cv::circle(pinhole, cv::Point(cvRound(p.x * 16), cvRound(p.y * 16)), 6 * 16, cv::Scalar(0, 0, 0),
               cv::FILLED, cv::LINE_AA, 4);
  // The lens model against OpenCV's own projection of the same rays.
  const cv::Matx33d camera(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  const std::vector<double> d(wide.begin(), wide.end());
  std::vector<cv::Point3d> rays;
  for (const cv::Point2d& p : places) rays.emplace_back((p.x - k.cx) / k.fx, (p.y - k.cy) / k.fy, 1.0);
  std::vector<cv::Point2d> projected;
  cv::projectPoints(rays, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), camera, d, projected);
  double largest_shift = 0.0;
  for (size_t i = 0; i < places.size(); ++i) {
    const cv::Point2d seen = distortedPixel(places[i], k, wide);
    EXPECT_NEAR(seen.x, projected[i].x, 1e-9);
    EXPECT_NEAR(seen.y, projected[i].y, 1e-9);
    largest_shift = std::max(largest_shift, cv::norm(seen - places[i]));
  }
  ASSERT_GT(largest_shift, 20.0) << "the premise: a lens that moves the corners";

  auto nearest = [](const std::vector<Eigen::Vector2d>& blobs, const cv::Point2d& p) {
    double best = 1e9;
    for (const Eigen::Vector2d& b : blobs) best = std::min(best, std::hypot(b.x() - p.x, b.y() - p.y));
    return best;
  };
  LensRemap through(LensRemap::Direction::kThroughLens), out(LensRemap::Direction::kOutOfLens);
  cv::Mat seen, straight;
  through.apply(pinhole, seen, k, wide);
  const std::vector<Eigen::Vector2d> seen_blobs = test::darkBlobs(seen, 40, 400);
  out.apply(seen, straight, k, wide);
  const std::vector<Eigen::Vector2d> straight_blobs = test::darkBlobs(straight, 40, 400);
  int inside = 0;
  for (const cv::Point2d& p : places) {
    const cv::Point2d lens = distortedPixel(p, k, wide);
    if (lens.x < 8 || lens.y < 8 || lens.x > k.width - 8 || lens.y > k.height - 8)
      continue;  // off the picture
    ++inside;
    // (A dot the lens squeezes has its centroid a little off its centre's
    // image: up to 0.3 px in the corners of this lens.)
    EXPECT_LT(nearest(seen_blobs, lens), 0.4) << "through the lens: " << p;
    EXPECT_LT(nearest(straight_blobs, p), 0.2) << "out of the lens again: " << p;
  }
  EXPECT_GE(inside, 30);
  // Without a lens, the picture is passed on as it is.
  cv::Mat same;
  through.apply(pinhole, same, k, LensCoefficients{});
  EXPECT_EQ(same.data, pinhole.data);
}

}  // namespace
}  // namespace baxter
