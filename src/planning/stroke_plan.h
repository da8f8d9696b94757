// The stroke planner's whole pipeline, as the command line and the drawing
// session run it: an input (an image file, an SVG file or a built-in shape)
// becomes strokes placed on the sheet, ordered, and timed into a
// PenTrajectory.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "model/scene_config.h"
#include "planning/input_reference.h"
#include "planning/pen_trajectory.h"
#include "planning/shapes.h"
#include "planning/stroke.h"
#include "planning/stroke_extraction.h"
#include "planning/stroke_timing.h"

namespace baxter {

// Where the strokes' order comes from.
enum class StrokeOrdering {
  kAutomatic,       // shortest travel for images and SVG, as given for shapes (the thesis's order)
  kShortestTravel,  // orderStrokes
  kAsGiven,         // the input's own order and directions
};

// What an input is.
enum class StrokeInputKind { kImage, kSvg, kShape };

// Parameters of the pipeline, SI units.
struct StrokePlanConfig {
  // Size on the sheet, at most one of the two. metres_per_pixel is the r of
  // eq. 10 for an image (image centre at centre); for an SVG it is metres
  // per CSS pixel (page centre at centre). fit_size fits the strokes'
  // bounds into width x height (a height of zero: the width only), their
  // centre at centre. With neither, an image fits default_fit_size and an
  // SVG keeps its own size.
  double metres_per_pixel = 0.0;
  Eigen::Vector2d fit_size = Eigen::Vector2d::Zero();
  Eigen::Vector2d default_fit_size{0.30, 0.20};
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // m, sheet frame
  double svg_tolerance = 5e-5;                       // m on the sheet, flattening of SVG curves
  StrokeExtractionConfig extraction;
  StrokeOrdering ordering = StrokeOrdering::kAutomatic;
  StrokeTimingConfig timing;
  SheetConfig sheet;  // the drawing must lie on it, and is told when it covers the dots
  // A plan of more strokes, or of a drawing time estimated longer, is
  // refused unless allow_long_plans: such inputs are mostly photographs or
  // noise, and their timing would take gigabytes.
  int max_strokes = 5000;
  double max_plan_duration = 3600.0;  // s
  bool allow_long_plans = false;
};

// The result, with what is worth telling about it.
struct StrokePlan {
  StrokeInputKind kind = StrokeInputKind::kImage;
  std::vector<Stroke> strokes;  // sheet frame, m, in drawing order
  PenTrajectory trajectory;
  TrajectoryFigures figures;
  bool reordered = false;
  double pen_up_travel_as_given = 0.0;  // m, penUpTravel in the input's order
  double pen_up_travel = 0.0;           // m, penUpTravel in the drawing order
  RasterStrokes raster;                 // for images: pixel strokes and stage times
  InputReference reference;             // the drawing the input asks for, placed as the strokes are
  std::vector<std::string> notes;       // e.g. a reduced image, a drawing over the dots
};

// An input, typed: a file (image or SVG) or a built-in shape.
struct StrokeSource {
  StrokeInputKind kind = StrokeInputKind::kShape;
  std::string path;  // image or SVG file
  ShapeSpec shape;   // kShape
  // How messages name the input: the path, or the shape's text form.
  std::string name() const { return kind == StrokeInputKind::kShape ? shapeSpecText(shape) : path; }
};

// The input a text names (the command line's syntax): "shape:..." a shape
// (parsed; throws as parseShapeSpec), otherwise a file as strokeInputKind
// tells.
StrokeSource strokeSource(const std::string& input);

// What the input names: "shape:..." a shape, a .svg file (or a file that
// starts like one) an SVG, anything else an image.
StrokeInputKind strokeInputKind(const std::string& input);

// Runs the pipeline. Throws std::runtime_error with one line naming the
// input and what is wrong: missing, empty or undecodable file, no dark
// pixel, no path in an SVG, a bad shape, a bad size, centre or timing
// parameter (every number finite and in range), a drawing larger than the
// sheet or reaching off it, or, unless allow_long_plans, more than
// max_strokes strokes or a drawing time over max_plan_duration.
StrokePlan planStrokes(const StrokeSource& source, const StrokePlanConfig& config);
// planStrokes(strokeSource(input), config), messages naming the input as given.
StrokePlan planStrokes(const std::string& input, const StrokePlanConfig& config);

}  // namespace baxter
