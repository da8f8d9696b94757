// What the stroke planner writes: strokes.json and strokes.svg (the strokes
// in sheet millimetres, in drawing order) and preview.png (the planned
// motion on a picture of the sheet).
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "model/scene_config.h"
#include "planning/pen_trajectory.h"
#include "planning/stroke.h"

namespace baxter {

// {"strokes": [{"points": [[x_mm, y_mm], ...]}, ...]} in the sheet frame
// (origin at the drawing zone's centre, x right, y down), millimetres.
// Throws std::runtime_error on a point that is not finite.
std::string strokesJson(const std::vector<Stroke>& strokes);

// The strokes read back from strokesJson's text; throws naming source_name
// and the field that is wrong.
std::vector<Stroke> strokesFromJson(const std::string& text, const std::string& source_name);

// An SVG of the sheet (its size in millimetres, the user units millimetres
// of the sheet frame) with one polyline per stroke in drawing order; read
// back as an input it gives the same strokes.
std::string strokesSvg(const std::vector<Stroke>& strokes, const SheetConfig& sheet);

// A picture of the sheet, paper white, its dots grey: pen-down motion in
// blue, pen-up travel in orange, each stroke's first point in green.
cv::Mat renderPreview(const PenTrajectory& trajectory, const SheetConfig& sheet, double pixels_per_mm = 3.0);

// Writes a picture through a temporary file and a rename; throws naming the
// path.
void writeImageAtomically(const std::string& path, const cv::Mat& image);

}  // namespace baxter
