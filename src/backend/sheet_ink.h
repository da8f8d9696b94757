// What someone other than the robot may do to a simulation's sheet: put ink
// on it by hand and take it and put it back a little off. The twin (sim/)
// implements it; the game's simulated person (src/game/simulated_person.h)
// uses it. Never for control or vision code, which must make do with the
// backend contract.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace baxter {

class SheetInk {
 public:
  virtual ~SheetInk() = default;

  // The size of the ink image (SimulationTruth::inkImage), in pixels: the
  // sheet in sheet coordinates, row 0 along its top edge.
  virtual cv::Size inkImageSize() const = 0;
  // Its scale, pixels per metre.
  virtual double inkPixelsPerMetre() const = 0;
  // The pixel of the ink image that holds a sheet point (m, sheet frame).
  virtual cv::Point2d inkPixel(const Eigen::Vector2d& sheet_point) const = 0;
  // Puts ink on the paper: mask is 8-bit, inkImageSize(), 255 full ink,
  // lower values lighter ink blended with the paper. Where it is at least
  // half dark it is ink of the truth's ink image too.
  virtual void addInk(const cv::Mat& mask) = 0;
  // Moves the sheet (paper, board, dots and ink) in its own plane by shift
  // (m, along its own x and y) and a rotation (rad) about its normal
  // through the zone's centre. Call it with the pen off the paper.
  virtual void moveSheetInPlane(const Eigen::Vector2d& shift, double rotation) = 0;
};

}  // namespace baxter
