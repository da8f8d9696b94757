#include "vision/sheet_estimation.h"

#include <stdexcept>
#include <string>

#include "vision/sheet_pose.h"

namespace baxter {

namespace {

void holdFor(RobotBackend& robot, const RobotState& hold, double seconds) {
  const int ticks = std::max(1, static_cast<int>(seconds / robot.controlPeriod()));
  for (int t = 0; t < ticks; ++t) {
    robot.write(ArmSide::kLeft, {CommandMode::kPosition, hold.left.position});
    robot.write(ArmSide::kRight, {CommandMode::kPosition, hold.right.position});
    robot.waitForNextTick();
  }
}

}  // namespace

SheetEstimate estimateSheetPose(RobotBackend& robot, const ArmChain& camera_chain, const SheetConfig& sheet,
                                const SheetEstimationConfig& config) {
  DotTracker tracker(config.dots);
  SheetPoseEstimator estimator(sheet.dotCenters());
  RobotState hold;
  robot.read(hold);
  SheetEstimate estimate;
  int refined = 0;
  std::string problem = "no picture";
  CameraFrame last_picture;  // kept to show what was seen when it fails
  for (int frame = 0; frame < config.max_frames && refined < config.frames_to_refine; ++frame) {
    if (frame > 0) holdFor(robot, hold, config.seconds_between_frames);
    CameraFrame picture;
    ++estimate.frames;
    if (!robot.grabLeftHandImage(picture)) {
      problem = "the hand camera gave no picture";
      continue;
    }
    last_picture = picture;
    if (tracker.process(picture.image) < 4) {
      problem = tracker.lastProblem();
      estimate.dot_candidates = tracker.candidates();
      estimator.dotsLost();
      refined = 0;
      continue;
    }
    const SheetPoseEstimate pose = estimator.estimate(tracker.dots(), picture.intrinsics);
    if (!pose.valid || pose.residual_px > config.max_residual_px) {
      problem = "the dots fit no sheet pose (residual " + std::to_string(pose.residual_px) + " px)";
      estimate.dot_candidates.assign(tracker.dots().begin(), tracker.dots().end());
      tracker.reset();
      estimator.reset();
      refined = 0;
      continue;
    }
    RobotState state;
    robot.read(state);
    estimate.cMo = pose.cMo;
    estimate.rMc = camera_chain.tipPose(state.left.position);
    estimate.rMo = estimate.rMc * estimate.cMo;
    estimate.residual_px = pose.residual_px;
    estimate.dot_pixels = tracker.dots();
    estimate.last_frame = picture;
    estimate.dot_candidates.clear();
    ++refined;
  }
  if (refined < config.frames_to_refine) {
    SheetEstimate seen;
    seen.frames = estimate.frames;
    seen.last_frame = last_picture;
    seen.dot_candidates = std::move(estimate.dot_candidates);
    throw SheetNotFound("the sheet's four dots were not found in " + std::to_string(estimate.frames) +
                            " hand camera pictures: " + problem,
                        std::move(seen));
  }
  return estimate;
}

}  // namespace baxter
