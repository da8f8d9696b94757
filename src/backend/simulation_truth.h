// Ground truth that only a simulation knows: the true sheet pose, the ink on
// the paper, the true pen force. For tests and tools, never for control or
// vision code, which must make do with the backend contract.
#pragma once

#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <vector>

namespace baxter {

// One period during which the pen tip touched the paper.
struct ContactInterval {
  double start_time = 0.0;  // s
  double end_time = 0.0;    // s (equal to start_time while still touching)
  double max_force = 0.0;   // N, the largest normal force in the interval
};

class SimulationTruth {
 public:
  virtual ~SimulationTruth() = default;

  // rMo: the true pose of the sheet frame in the robot base frame.
  virtual Eigen::Isometry3d trueSheetPose() const = 0;
  // The hand camera's true mount: the left hand camera's optical frame in
  // the frame of the link it is mounted on (the URDF's left_hand_camera
  // joint as it truly is).
  virtual Eigen::Isometry3d trueHandCameraMount() const = 0;
  // The pen's true tip from the model's, in the pen's frame, m.
  virtual Eigen::Vector3d truePenTipOffset() const = 0;
  // The normal force of the pen tip on the paper now, N (0 without contact).
  virtual double truePenForce() const = 0;
  // The true pen tip position in the sheet frame, m.
  virtual Eigen::Vector3d truePenTipInSheet() const = 0;
  // The ink on the paper: 8-bit, 255 where there is ink, in sheet
  // coordinates (row 0 along the sheet's top edge), inkPixelsPerMetre().
  virtual const cv::Mat& inkImage() const = 0;
  virtual double inkPixelsPerMetre() const = 0;
  // The pixel of inkImage() that holds a sheet point (m, sheet frame).
  virtual cv::Point2d inkPixel(const Eigen::Vector2d& sheet_point) const = 0;
  // Every contact of the pen with the paper so far.
  virtual const std::vector<ContactInterval>& contactTimeline() const = 0;
};

}  // namespace baxter
