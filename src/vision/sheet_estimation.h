// The sheet in the robot frame from the hand camera (the thesis's Algorithm
// 5, steps 2 and 3): grab pictures until four dots are tracked, estimate
// cMo, and express it in the robot frame, rMo = rMc · cMo.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "backend/robot_backend.h"
#include "model/arm_chain.h"
#include "model/scene_config.h"
#include "vision/dot_tracker.h"

namespace baxter {

struct SheetEstimationConfig {
  DotTrackerConfig dots;
  int max_frames = 40;                   // pictures to try before giving up
  int frames_to_refine = 4;              // pictures whose poses refine the estimate
  double seconds_between_frames = 0.05;  // the arms hold still meanwhile
  double max_residual_px = 3.0;          // a worse fit means the wrong blobs were taken
};

// The result of one estimation.
struct SheetEstimate {
  Eigen::Isometry3d rMo = Eigen::Isometry3d::Identity();  // sheet in robot base
  Eigen::Isometry3d cMo = Eigen::Isometry3d::Identity();  // sheet in camera
  Eigen::Isometry3d rMc = Eigen::Isometry3d::Identity();  // camera in robot base
  double residual_px = 0.0;                               // of the last frame
  int frames = 0;                                         // pictures grabbed
  std::array<Eigen::Vector2d, 4> dot_pixels{};            // in the last picture
  CameraFrame last_frame;
  // px: the dot-like blobs of the last whole-picture search that did not
  // give the four dots (empty when the dots were found).
  std::vector<Eigen::Vector2d> dot_candidates;
};

// The dots were not found: what the camera saw is kept (seen.last_frame,
// the last picture; seen.dot_candidates, what the search found in it;
// seen.frames), the pose is not.
struct SheetNotFound : std::runtime_error {
  SheetNotFound(const std::string& message, SheetEstimate seen_so_far)
      : std::runtime_error(message), seen(std::move(seen_so_far)) {}
  SheetEstimate seen;
};

// Estimates the sheet pose, holding both arms where they are meanwhile.
// camera_chain is the left arm's chain to its hand camera frame. Throws
// SheetNotFound saying what was seen when the dots cannot be found.
SheetEstimate estimateSheetPose(RobotBackend& robot, const ArmChain& camera_chain, const SheetConfig& sheet,
                                const SheetEstimationConfig& config = {});

}  // namespace baxter
