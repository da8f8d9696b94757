// Judging a drawing (the thesis's section 6 and beyond): a front view of the
// drawing zone from the camera picture, the expected and planned pictures
// from pen paths, the thesis's match value (matchShapes with Hu moments,
// eq. 30) and metric measures in sheet millimetres that do not share its
// known false-perfect failure (OpenCV issue 16997).
#pragma once

#include <Eigen/Core>
#include <array>
#include <opencv2/core.hpp>
#include <vector>

#include "model/scene_config.h"

namespace baxter {

// The front view: the drawing zone between the four dot centres, seen
// square on, at a fixed scale. Pixel (0, 0) is the upper-left dot's centre.
// The zone is the sheet's (frontViewOf); by default the default sheet's.
struct FrontView {
  double px_per_mm = 2.0;
  double zone_width = SheetConfig().dot_spacing_x;   // m, between the dot centres along sheet x
  double zone_height = SheetConfig().dot_spacing_y;  // m, along sheet y
  double dot_blank_mm = 11.0;                        // half side of the square blanked over each dot
  // Marks drawn on the sheet on purpose before the drawing (a calibration's,
  // run --calibrate): sheet points (m) blanked, as the dots are, by squares
  // of half side mark_blank_mm.
  std::vector<Eigen::Vector2d> blanked_marks;
  double mark_blank_mm = 8.0;

  cv::Size size() const;
  // The front-view pixel of a sheet point (m, sheet frame).
  cv::Point2d pixel(const Eigen::Vector2d& sheet_point) const;
  // Whether a sheet point is under one of the squares blanked over the dots
  // or the marks.
  bool blanked(const Eigen::Vector2d& sheet_point) const;
};

// The front view of a sheet's drawing zone (between its dot centres), at
// the default scale.
FrontView frontViewOf(const SheetConfig& sheet);

// A pen path on the sheet: sheet-frame points (m), one polyline per stroke.
using SheetPolylines = std::vector<std::vector<Eigen::Vector2d>>;

// A drawing as the measures see it: the ink (255 on 0) and its centre line
// (one pixel wide).
struct DrawingImage {
  cv::Mat ink;
  cv::Mat centre_line;
  // The centre line with its staircase pixels thinned out, which its length
  // is counted on: the centre line itself where it came from centreLineOf
  // (thinning a thinned line changes nothing), the thinned drawn line of a
  // path. Empty: thinned at each comparison.
  cv::Mat length_line;
};

// The centre line of ink (255 on 0) by Guo-Hall thinning, one pixel wide:
// the way every DrawingImage made from ink gets its centre line.
cv::Mat centreLineOf(const cv::Mat& ink);

// The length of a one-pixel centre line, mm: the steps between its
// neighbouring pixels counted with Vossepoel and Smeulders' weights (0.980
// px along a row or a column, 1.406 px diagonally, 0.091 px less at every
// change of direction), under 1 % from a straight line's true length in
// any direction where the plain 1 and sqrt(2) count is up to 8 % long.
// Staircase pixels (a row and a column step where one diagonal would do)
// are thinned out first, as centreLineOf does.
double centreLineLengthMm(const cv::Mat& centre_line, const FrontView& view);
// The same of a drawing's centre line, thinned once already (length_line).
double centreLineLengthMm(const DrawingImage& image, const FrontView& view);

// The camera picture warped to the front view (grey), from the dot centres
// in the picture (clockwise from the upper-left).
cv::Mat warpToFrontView(const cv::Mat& camera_image, const std::array<Eigen::Vector2d, 4>& dot_pixels,
                        const FrontView& view);

// The ink of a front view: dark pixels (below threshold, 0-255) with the
// dots' corners blanked, and its centre line by Guo-Hall thinning.
DrawingImage drawnImage(const cv::Mat& front_view_grey, const FrontView& view, int threshold = 150);

// The expected or planned drawing from pen paths: a filled circle of the
// stroke width at every point (the thesis's way), joined between points.
DrawingImage pathImage(const SheetPolylines& paths, const FrontView& view, double stroke_width_m = 0.002);

// How a drawing compares with the expected one.
struct DrawingComparison {
  double match = 0.0;            // matchShapes I1 on Hu moments (eq. 30), lower is better, 0 identical
  double chamfer_mm = 0.0;       // symmetric mean distance between the centre lines
  double p95_distance_mm = 0.0;  // 95th percentile of both directions' distances
  double coverage = 0.0;         // fraction of the expected line with ink within the tolerance
  double spurious_ink = 0.0;     // fraction of the ink farther than the tolerance from any expected line
  // Lengths along the centre lines (as centreLineLengthMm): of the expected
  // line with no drawn line within the tolerance (a part left out), and of
  // the drawn line farther than the tolerance from the expected one (a part
  // added, e.g. a spur). With nothing drawn, all of the expected line is
  // missing; with nothing expected, all of the drawn line is extra.
  double missing_length_mm = 0.0;
  double extra_length_mm = 0.0;
};

// How far a drawing lies from the expected one as a whole: the shift of its
// ink that best lines it up with the expected ink (phase correlation of
// the two pictures; sheet frame, m, drawn minus expected). NaN when either
// has no ink.
Eigen::Vector2d drawingShift(const DrawingImage& expected, const DrawingImage& drawn, const FrontView& view);

// Compares a drawing with the expected one; tolerance 1.5 mm by default.
// An empty drawing gives coverage 0 and infinite distances.
DrawingComparison compareDrawings(const DrawingImage& expected, const DrawingImage& drawn,
                                  const FrontView& view, double tolerance_mm = 1.5);

}  // namespace baxter
