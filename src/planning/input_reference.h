// The drawing an input asks for, placed on the sheet exactly as the planned
// strokes are: what a drawing is judged against, so that what the planner
// leaves out or adds (a dropped line, a thinning spur) counts as a defect.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "planning/stroke.h"

namespace baxter {

// The input's own drawing: an image's ink with its map to the sheet, or the
// exact paths of an SVG or a built-in shape.
struct InputReference {
  // An image: its ink as the extraction sees it (255 ink on 0, thresholded,
  // at the processed size); empty for SVG and shapes.
  cv::Mat ink;
  // Pixel (u, v) of ink, its centre at integer (u, v), lies at sheet point
  // sheet_from_pixel * (u, v, 1) (m): the placement the planned strokes got.
  Eigen::Matrix<double, 2, 3> sheet_from_pixel = Eigen::Matrix<double, 2, 3>::Zero();
  // An SVG (its flattened paths, before ordering) or a shape (its true
  // curves, finely sampled): sheet frame, m; empty for images.
  std::vector<Stroke> paths;

  // Whether the reference is an image's ink (else paths).
  bool isImage() const { return !ink.empty(); }
};

// The largest distance between neighbouring points of a shape's reference
// paths, m.
constexpr double kReferenceSampleSpacing = 0.25e-3;

}  // namespace baxter
