// Finding and tracking the sheet's four black dots in the hand camera's
// pictures, after the thesis's Algorithm 1, with ViSP's vpDot2.
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace baxter {

// The dots' features for the whole-image search (vpDot2's parameters).
struct DotTrackerConfig {
  double expected_diameter_px = 10.0;      // a 15 mm dot seen from about 0.6 m
  double size_precision = 0.4;             // 0: any size, 1: exactly the expected size
  double ellipsoid_shape_precision = 0.6;  // 0: any shape, 1: a perfect ellipse
  int grey_level_max = 90;                 // a dot's pixels are darker than this (0-255)
  int max_candidates = 12;                 // more dark blobs than this: give up the frame
};

// One dot tracker for four dots. Not thread safe.
class DotTracker {
 public:
  explicit DotTracker(DotTrackerConfig config = {});
  ~DotTracker();
  DotTracker(DotTracker&&) noexcept;
  DotTracker& operator=(DotTracker&&) noexcept;

  // Processes one BGR or grey picture: tracks the four dots around their
  // last positions, or searches the whole picture when fewer than four were
  // tracked last time. Returns how many are tracked now (4 when all are).
  int process(const cv::Mat& image);

  // The dot centres in pixels, clockwise from the upper-left one (valid when
  // process() returned 4).
  const std::array<Eigen::Vector2d, 4>& dots() const { return dots_; }
  // Whether the last picture gave four dots.
  bool tracking() const { return tracked_ == 4; }
  // Why the last picture did not give four dots, for error messages.
  const std::string& lastProblem() const { return problem_; }
  // The centres in pixels of every dot-like blob the last whole-picture
  // search found (fewer or more than four when it failed), to show what
  // the search saw.
  const std::vector<Eigen::Vector2d>& candidates() const { return candidates_; }
  // Forgets the dots: the next picture is searched whole.
  void reset();

 private:
  bool searchWholeImage();
  bool trackAroundLastPositions();

  struct Impl;
  std::unique_ptr<Impl> impl_;
  DotTrackerConfig config_;
  std::array<Eigen::Vector2d, 4> dots_;
  std::vector<Eigen::Vector2d> candidates_;
  int tracked_ = 0;
  std::string problem_;
};

// Orders four points clockwise on the screen (image y down), starting with
// the upper-left one.
std::array<Eigen::Vector2d, 4> orderClockwiseFromUpperLeft(const std::array<Eigen::Vector2d, 4>& points);

}  // namespace baxter
