// What a person sees along each stroke of a drawing: where the line is
// broken, how much of each landing is lost, how far the ink cuts each corner
// and runs past each end. Measured on any ink picture in a front view: the
// twin's true ink (truthFrontView) or the camera's (drawnImage).
#pragma once

#include <functional>
#include <opencv2/core.hpp>
#include <vector>

#include "evaluation/drawing_evaluation.h"

namespace baxter {

// The twin's true ink (SimulationTruth::inkImage, 255 on 0, in sheet
// coordinates) seen in a front view: ink_pixel maps a sheet point (m) to
// the ink image's pixel. The result's ink is 255 on 0 with the dots'
// corners blanked as drawnImage does, and its centre line by the same
// thinning.
DrawingImage truthFrontView(const cv::Mat& ink_image,
                            const std::function<cv::Point2d(const Eigen::Vector2d&)>& ink_pixel,
                            const FrontView& view);

struct StrokeBreakConfig {
  // Half the length of the cross-section probed for ink at each point of a
  // stroke, across it: the ink counts as there when any pixel of it is
  // within this of the stroke's line, across the line.
  double probe_half_width_mm = 1.5;
  double min_break_mm = 0.5;        // a shorter run without ink is not a break
  double landing_length_mm = 10.0;  // the part of a stroke after its landing
  double corner_angle_deg = 45.0;   // a turn at least this sharp is a corner
  double corner_window_mm = 2.0;    // the turn measured between the directions this far either side
  double overshoot_probe_half_width_mm = 0.5;  // across the line's extension past an end
  double overshoot_search_mm = 10.0;           // the farthest an overshoot is looked for
};

// One stroke's figures.
struct StrokeBreakFigures {
  int stroke = 0;           // its index in the paths
  double length_mm = 0.0;   // the stroke's own length
  int breaks = 0;           // runs without ink of at least min_break_mm
  double missing_mm = 0.0;  // their total length
  double longest_break_mm = 0.0;
  double landing_missing_mm = 0.0;         // missing length within landing_length_mm of the start
  std::vector<Eigen::Vector2d> corners;    // m, sheet frame, the stroke's corners
  std::vector<double> corner_distance_mm;  // from each corner to the nearest ink
  double start_overshoot_mm = 0.0;         // ink past the start, along the line, beyond the pen's width
  double end_overshoot_mm = 0.0;           // ink past the end
};

// The whole drawing's.
struct StrokeBreakSummary {
  std::vector<StrokeBreakFigures> strokes;
  double length_mm = 0.0;
  int breaks = 0;
  double missing_mm = 0.0;
  double missing_fraction = 0.0;  // missing_mm over length_mm
  double longest_break_mm = 0.0;
  double landing_missing_mm = 0.0;  // the mean over the strokes
  int corners = 0;
  double max_corner_distance_mm = 0.0;
  double mean_corner_distance_mm = 0.0;
  double max_overshoot_mm = 0.0;
  double mean_overshoot_mm = 0.0;  // over every start and end
  // 255 on 0 in the front view: the stretches of the strokes found missing.
  cv::Mat missing;
};

// The breaks of an ink picture (255 on 0, a front view's size) along the
// strokes (sheet frame, m). half_pen_width_mm is subtracted from the ink
// found past an end (the pen's own round tip is no overshoot).
StrokeBreakSummary strokeBreaks(const SheetPolylines& strokes, const cv::Mat& ink, const FrontView& view,
                                double half_pen_width_mm, const StrokeBreakConfig& config = {});

// Half the mean width of a drawing's lines (its ink's area over its centre
// line's length), mm; 0 for an empty drawing.
double halfLineWidthMm(const DrawingImage& drawing, const FrontView& view);

// A picture for a person: the expected drawing in grey, the drawn ink in
// black, the missing stretches in red and the ink farther than tolerance
// from any expected line in blue (BGR, the front view's size).
cv::Mat breaksPicture(const DrawingImage& expected, const DrawingImage& drawn, const cv::Mat& missing,
                      const FrontView& view, double tolerance_mm = 1.5);

}  // namespace baxter
