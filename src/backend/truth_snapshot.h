// The twin's ground truth kept in a folder: what a simulation served over
// ROS (baxter-twin-ros --truth-out) knew when it stopped, so that a run
// driven over ROS can be judged afterwards as a direct simulation is
// (baxter-draw report BAG --truth DIR). The folder holds truth.json (the
// true sheet pose, camera mount, pen tip offset, contacts, the ink image's
// scale and origin) and truth_ink.png (the ink on the paper, 255 where
// there is ink, in sheet coordinates).
#pragma once

#include <string>

#include "backend/simulation_truth.h"

namespace baxter {

// A SimulationTruth read back from a folder: it answers what the twin knew
// when the folder was written (the pen force and tip as they were then).
class TruthSnapshot : public SimulationTruth {
 public:
  Eigen::Isometry3d trueSheetPose() const override { return sheet_pose_; }
  Eigen::Isometry3d trueHandCameraMount() const override { return camera_mount_; }
  Eigen::Vector3d truePenTipOffset() const override { return pen_tip_offset_; }
  double truePenForce() const override { return pen_force_; }
  Eigen::Vector3d truePenTipInSheet() const override { return pen_tip_in_sheet_; }
  const cv::Mat& inkImage() const override { return ink_; }
  double inkPixelsPerMetre() const override { return px_per_m_; }
  cv::Point2d inkPixel(const Eigen::Vector2d& sheet_point) const override;
  const std::vector<ContactInterval>& contactTimeline() const override { return contacts_; }
  // Robot time (s) when the snapshot was taken.
  double time() const { return time_; }

  // Throws std::runtime_error naming the folder, the file and the field.
  static TruthSnapshot load(const std::string& folder);

 private:
  Eigen::Isometry3d sheet_pose_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d camera_mount_ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d pen_tip_offset_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d pen_tip_in_sheet_ = Eigen::Vector3d::Zero();
  double pen_force_ = 0.0;
  cv::Mat ink_;
  double px_per_m_ = 0.0;
  cv::Point2d origin_px_;  // the pixel of the sheet frame's origin
  std::vector<ContactInterval> contacts_;
  double time_ = 0.0;
};

// Writes truth.json and truth_ink.png of truth into folder (which must
// exist), time being the robot time now (s). The ink image's mapping must be
// inkPixel(p) = origin + p * inkPixelsPerMetre() (checked; throws
// std::logic_error otherwise); throws std::runtime_error naming the file
// when it cannot be written.
void saveTruthSnapshot(const std::string& folder, const SimulationTruth& truth, double time);

}  // namespace baxter
