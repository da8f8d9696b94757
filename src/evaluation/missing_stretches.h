// The stretches of a drawing's strokes that its ink leaves out, as short
// strokes to draw again: what completing a drawing re-plans after looking
// at it (the camera's front view on the robot; any ink picture in a front
// view will do).
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "evaluation/drawing_evaluation.h"

namespace baxter {

struct MissingStretchConfig {
  // A point of a stroke is missing when no ink is within this of it: the
  // line is not on the point itself. (Not the coverage's measure, the
  // drawn centre line within 1.5 mm: a line drawn again beside ink that
  // went astray merges with it, their centre line runs between the two, and
  // the same stretch would be found missing pass after pass. Measured on the
  // fast house with the velocity controller, 130 of 193 mm were.)
  double tolerance_mm = 0.5;
  double min_length_mm = 2.0;  // a shorter missing run is left as it is
  // Missing runs closer than this along a stroke are drawn as one stretch.
  double join_gap_mm = 3.0;
  // Each stretch runs this far into the ink on either side (within the
  // stroke), so that the new line joins the old one without a gap.
  double overlap_mm = 1.0;
  double step_mm = 0.25;  // the spacing of the points looked at along a stroke
};

// One stretch to draw again.
struct MissingStretch {
  int stroke = 0;                     // its stroke's index in the strokes
  double from_mm = 0.0;               // along the stroke from its first point, overlap included
  double to_mm = 0.0;                 // (past the stroke's length where it wraps round a closed stroke)
  double missing_mm = 0.0;            // the missing length it covers (its runs, without the overlap)
  std::vector<Eigen::Vector2d> path;  // sheet frame, m, the stroke's own points between from and to
};

// The stretches of the strokes (sheet frame, m) with no ink (255 on 0, in
// the view) within tolerance_mm, of at least min_length_mm, joined where
// they are closer than join_gap_mm and widened by overlap_mm, in stroke
// order. A closed stroke's stretch may wrap round its first point; a stroke
// with no ink at all is one stretch, the whole stroke. The squares the
// front view blanks over the dots (FrontView::dot_blank_mm) show no ink
// whatever was drawn there, so nothing in them counts as missing.
std::vector<MissingStretch> missingStretches(const SheetPolylines& strokes, const cv::Mat& ink,
                                             const FrontView& view, const MissingStretchConfig& config = {});

// Their paths, one polyline each.
SheetPolylines stretchPaths(const std::vector<MissingStretch>& stretches);

}  // namespace baxter
