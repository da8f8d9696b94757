// The person's move from two front views of the sheet, before and after it
// (the thesis's section 9.4): absdiff, threshold 130, Canny (100, 300,
// aperture 3), findContours, the first contour inside an area band, its
// centroid from the moments, and the cell of the board that holds it.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "evaluation/drawing_evaluation.h"
#include "game/tictactoe.h"
#include "planning/shapes.h"

namespace baxter {

struct MoveDetectionConfig {
  int difference_threshold = 130;  // grey levels of absdiff kept as evident change
  double canny_low = 100.0;
  double canny_high = 300.0;
  int canny_aperture = 3;
  // The thesis keeps contours of 900 to 3000 px. It gives no scale for its
  // front view; the band is taken at the project's own front-view scale of
  // 2 px/mm, where it holds the outlines of marks about 2.5 to 3.3 cm across
  // drawn with a 3-5 mm pen (measured in the twin: crosses 960-1750 px,
  // circles 1200-3000 px by their inner outline), and is scaled with the
  // square of the front view's px_per_mm.
  double min_contour_area_px = 900.0;
  double max_contour_area_px = 3000.0;
  double band_px_per_mm = 2.0;
  // Robustness to the two pictures not lining up exactly (the sheet moved,
  // dot centres a fraction of a pixel off): changes thinner than this are
  // taken away (a morphological opening) before the edges, so that slivers
  // along the board's lines do not count, and a contour must fit in one
  // cell.
  double sliver_width_mm = 1.5;
  // A change above this (but below difference_threshold) over at least
  // min_change_area_mm2 is a mark too faint to be taken.
  int faint_threshold = 40;
  double min_change_area_mm2 = 15.0;
};

// What the detection found.
enum class MoveDetectionStatus {
  kFound,      // a mark, in a free cell
  kNothing,    // no change on the sheet
  kTooFaint,   // a change, but too light for the threshold
  kTooSmall,   // an evident change, but no outline big enough
  kTooLarge,   // an evident change, but its outlines too big for the band
  kOffBoard,   // a mark outside the board
  kCellTaken,  // a mark in a cell that already holds one
};

// "found", "nothing", "too faint", ...
const char* moveDetectionStatusName(MoveDetectionStatus status);

struct MoveDetection {
  MoveDetectionStatus status = MoveDetectionStatus::kNothing;
  int cell = -1;                         // 0-8 when found (or the taken cell)
  cv::Point2d centroid_px{-1, -1};       // front view pixels
  Eigen::Vector2d centroid_sheet{0, 0};  // m, sheet frame
  double contour_area_px = 0.0;          // of the contour taken (or the largest seen)
  std::vector<cv::Point> contour;
  std::string message;  // what to tell the person when not found
  cv::Mat difference;   // absdiff thresholded (after the opening)
  cv::Mat edges;        // Canny's
};

// The cell (0-8) of the board that holds a sheet point, -1 outside it.
int boardCellAt(const TicTacToeBoard& board, const Eigen::Vector2d& sheet_point);

// The sheet point (m) of a front-view pixel.
Eigen::Vector2d frontViewToSheet(const FrontView& view, const cv::Point2d& pixel);

// Finds the person's mark from the grey front views before and after the
// move; state says which cells are already taken.
MoveDetection detectMove(const cv::Mat& before, const cv::Mat& after, const FrontView& view,
                         const TicTacToeBoard& board, const GameBoard& state,
                         const MoveDetectionConfig& config = {});

// A picture of a detection for people: the after view in grey, the evident
// change in red, the contour taken in green and its cell's number.
cv::Mat detectionPicture(const cv::Mat& after, const MoveDetection& detection);

}  // namespace baxter
