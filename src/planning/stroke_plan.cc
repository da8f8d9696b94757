#include "planning/stroke_plan.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "planning/shapes.h"
#include "planning/stroke_order.h"
#include "planning/svg_strokes.h"

namespace baxter {
namespace {

constexpr double kMetresPerCssPixel = 0.0254 / 96.0;

std::string lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
  return text;
}

bool startsLikeSvg(const std::string& path) {
  // Opening a FIFO would wait for a writer; the image reader refuses it.
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) return false;
  std::ifstream in(path, std::ios::binary);
  std::string head(512, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  const size_t first = head.find_first_not_of(" \t\r\n\xEF\xBB\xBF");
  if (first == std::string::npos) return false;
  return head.compare(first, 4, "<svg") == 0 ||
         (head.compare(first, 5, "<?xml") == 0 && head.find("<svg") != std::string::npos);
}

std::string millimetres(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", metres * 1000.0);
  return text;
}

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

std::string point(const Eigen::Vector2d& metres) {
  return "(" + millimetres(metres.x()) + ", " + millimetres(metres.y()) + ") mm";
}

// Numbers far outside these ranges are typing errors, and would make the
// stages below allocate without bound.
void validatePlanConfig(const std::string& input, const StrokePlanConfig& config) {
  if (!config.centre.allFinite() || config.centre.cwiseAbs().maxCoeff() > 1.0) {
    throw std::runtime_error(input + ": the centre must be within 1000 mm of the sheet's, not " +
                             point(config.centre));
  }
  if (config.metres_per_pixel != 0.0 && !(config.metres_per_pixel > 0.0 && config.metres_per_pixel <= 1.0)) {
    throw std::runtime_error(input + ": the scale must be a positive number of at most 1 m per pixel, not " +
                             number(config.metres_per_pixel) + " m per pixel");
  }
  for (const Eigen::Vector2d& size : {config.fit_size, config.default_fit_size}) {
    if (!size.allFinite() || size.minCoeff() < 0.0 || size.maxCoeff() > 10.0) {
      throw std::runtime_error(input + ": the size to fit must be between 0 and 10000 mm, not " +
                               millimetres(size.x()) + " x " + millimetres(size.y()) + " mm");
    }
  }
  if (!(config.svg_tolerance >= 1e-6 && config.svg_tolerance <= 1e-2)) {
    throw std::runtime_error(input + ": the SVG tolerance must be between 0.001 and 10 mm, not " +
                             number(config.svg_tolerance * 1000.0) + " mm");
  }
  if (!(config.max_plan_duration > 0.0) || config.max_strokes < 1) {
    throw std::runtime_error(input + ": the plan's bounds must be positive, not " +
                             std::to_string(config.max_strokes) + " strokes and " +
                             number(config.max_plan_duration) + " s");
  }
}

std::string hours(double seconds) {
  char text[32];
  if (seconds < 60) {
    std::snprintf(text, sizeof text, "%.0f s", seconds);
  } else if (seconds < 3600) {
    std::snprintf(text, sizeof text, "%.1f min", seconds / 60);
  } else {
    std::snprintf(text, sizeof text, "%.1f h", seconds / 3600);
  }
  return text;
}

const char* const kAllowLong = "; allow_long_plans (strokes --allow-long) plans it anyway";

std::vector<Stroke> pixelStrokes(const RasterStrokes& raster) {
  std::vector<Stroke> strokes;
  for (const auto& path : raster.strokes_px) strokes.push_back({path});
  return strokes;
}

}  // namespace

StrokeInputKind strokeInputKind(const std::string& input) {
  if (isShapeSpec(input)) return StrokeInputKind::kShape;
  const std::string lower = lowercase(input);
  if (lower.size() > 4 && lower.compare(lower.size() - 4, 4, ".svg") == 0) return StrokeInputKind::kSvg;
  return startsLikeSvg(input) ? StrokeInputKind::kSvg : StrokeInputKind::kImage;
}

StrokeSource strokeSource(const std::string& input) {
  StrokeSource source;
  source.kind = strokeInputKind(input);
  if (source.kind == StrokeInputKind::kShape) {
    source.shape = parseShapeSpec(input);
  } else {
    source.path = input;
  }
  return source;
}

namespace {

StrokePlan planSource(const StrokeSource& source, const std::string& input, const StrokePlanConfig& config) {
  validateTimingConfig(config.timing);
  validatePlanConfig(input, config);
  const bool scale_given = config.metres_per_pixel != 0.0;
  const bool fit_given = config.fit_size.x() != 0.0 || config.fit_size.y() != 0.0;
  if (scale_given && !(config.metres_per_pixel > 0.0)) {
    throw std::runtime_error(input + ": the scale must be positive, not " +
                             std::to_string(config.metres_per_pixel) + " m per pixel");
  }
  if (fit_given && !(config.fit_size.x() > 0.0)) {
    throw std::runtime_error(input + ": the width to fit must be positive, not " +
                             millimetres(config.fit_size.x()) + " mm");
  }
  if (scale_given && fit_given) {
    throw std::runtime_error(input + ": give either a scale or a size to fit, not both");
  }

  StrokePlan plan;
  plan.kind = source.kind;
  std::vector<Stroke> strokes;
  switch (plan.kind) {
    case StrokeInputKind::kShape:
      if (scale_given || fit_given) {
        throw std::runtime_error(input + ": a shape's size is part of its name (e.g. shape:circle:100), " +
                                 "not a scale or a size to fit");
      }
      strokes = shapeStrokes(source.shape, config.centre);
      plan.reference.paths = shapeCurves(source.shape, config.centre, kReferenceSampleSpacing);
      break;
    case StrokeInputKind::kImage: {
      plan.raster = extractStrokesFromFile(source.path, config.extraction);
      if (plan.raster.strokes_px.empty()) {
        throw std::runtime_error(input + ": nothing left to draw after thinning (only specks)");
      }
      if (plan.raster.downscaled()) {
        plan.notes.push_back(input + ": the image of " + std::to_string(plan.raster.image_size.width) + "x" +
                             std::to_string(plan.raster.image_size.height) + " px was reduced to " +
                             std::to_string(plan.raster.processed_size.width) + "x" +
                             std::to_string(plan.raster.processed_size.height) + " px before thinning");
      }
      StrokePlacement placement;
      if (scale_given) {
        strokes = pixelStrokesToSheet(plan.raster, config.metres_per_pixel, config.centre);
        placement = pixelPlacement(plan.raster, config.metres_per_pixel, config.centre);
      } else {
        const std::vector<Stroke> pixel_strokes = pixelStrokes(plan.raster);
        placement =
            fitPlacement(pixel_strokes, fit_given ? config.fit_size : config.default_fit_size, config.centre);
        strokes = scaleAndMoveStrokes(pixel_strokes, placement.scale, placement.offset);
      }
      plan.reference.ink = plan.raster.ink;
      plan.reference.sheet_from_pixel = processedPixelToSheet(plan.raster, placement);
      break;
    }
    case StrokeInputKind::kSvg: {
      // The flattening tolerance holds on the sheet: a first, coarse pass
      // finds the scale.
      const SvgStrokes probe = loadSvgStrokes(source.path, 1e-4);
      double scale = 1.0;  // sheet metres per document metre
      if (scale_given) scale = config.metres_per_pixel / kMetresPerCssPixel;
      if (fit_given) {
        const Eigen::Vector2d size = strokeBounds(probe.strokes).size();
        scale = size.x() > 0 ? config.fit_size.x() / size.x() : 1.0;
        if (config.fit_size.y() > 0 && size.y() > 0) scale = std::min(scale, config.fit_size.y() / size.y());
        if (size.x() <= 0 && size.y() > 0) scale = config.fit_size.x() / size.y();
      }
      const SvgStrokes svg = loadSvgStrokes(source.path, config.svg_tolerance / scale);
      if (svg.skipped_text_elements > 0) {
        plan.notes.push_back(input + ": " + std::to_string(svg.skipped_text_elements) +
                             " text element(s) not drawn (convert text to paths to draw it)");
      }
      if (fit_given) {
        strokes = fitStrokes(svg.strokes, config.fit_size, config.centre);
      } else {
        const bool page_known = svg.page_size.x() > 0 && svg.page_size.y() > 0;
        const Eigen::Vector2d page_centre = page_known ? Eigen::Vector2d(svg.page_origin + svg.page_size / 2)
                                                       : strokeBounds(svg.strokes).centre();
        strokes = scaleAndMoveStrokes(svg.strokes, scale, config.centre - scale * page_centre);
      }
      plan.reference.paths = strokes;
      break;
    }
  }

  for (const Stroke& stroke : strokes) {
    for (const Eigen::Vector2d& p : stroke.points) {
      if (!p.allFinite()) throw std::runtime_error(input + ": the drawing has a point that is not a number");
    }
  }
  // On the paper, the sheet frame's origin at its centre.
  const StrokeBounds placed = strokeBounds(strokes);
  const Eigen::Vector2d sheet(config.sheet.width, config.sheet.height);
  const std::string sheet_size = millimetres(sheet.x()) + " x " + millimetres(sheet.y()) + " mm";
  const std::string drawing_size =
      millimetres(placed.size().x()) + " x " + millimetres(placed.size().y()) + " mm";
  if ((placed.size().array() > sheet.array()).any()) {
    throw std::runtime_error(input + ": the drawing (" + drawing_size + ") is larger than the sheet (" +
                             sheet_size + "); give a smaller size");
  }
  if ((placed.min.array() < -sheet.array() / 2).any() || (placed.max.array() > sheet.array() / 2).any()) {
    throw std::runtime_error(input + ": the drawing (" + drawing_size + ", " + point(placed.min) + " to " +
                             point(placed.max) + ") reaches off the sheet (" + sheet_size + ", " +
                             point(-sheet / 2) + " to " + point(sheet / 2) + "); move its centre");
  }
  if (!config.allow_long_plans && strokes.size() > static_cast<size_t>(config.max_strokes)) {
    throw std::runtime_error(input + ": " + std::to_string(strokes.size()) + " strokes are more than the " +
                             std::to_string(config.max_strokes) +
                             " a line drawing needs (a photograph or noise?)" + kAllowLong);
  }

  const bool reorder =
      config.ordering == StrokeOrdering::kShortestTravel ||
      (config.ordering == StrokeOrdering::kAutomatic && plan.kind != StrokeInputKind::kShape);
  plan.pen_up_travel_as_given = penUpTravel(strokes);
  if (reorder) {
    plan.strokes = orderStrokes(strokes).strokes;
    plan.reordered = true;
  } else {
    plan.strokes = strokes;
  }
  plan.pen_up_travel = penUpTravel(plan.strokes);

  // The pen must stay clear of the dots the camera finds the sheet by.
  const StrokeBounds bounds = strokeBounds(plan.strokes);
  const Eigen::Vector2d clear(config.sheet.dot_spacing_x / 2 - config.sheet.dot_diameter,
                              config.sheet.dot_spacing_y / 2 - config.sheet.dot_diameter);
  if ((bounds.min.array() < -clear.array()).any() || (bounds.max.array() > clear.array()).any()) {
    plan.notes.push_back(input + ": the drawing (" + millimetres(bounds.size().x()) + " x " +
                         millimetres(bounds.size().y()) + " mm) reaches beyond the zone clear of the dots (" +
                         millimetres(2 * clear.x()) + " x " + millimetres(2 * clear.y()) +
                         " mm around the centre); a smaller size would keep the dots clean");
  }

  // The drawing time is at least the pen's way at full speed, known before
  // the timing allocates a sample per tick of it.
  auto refuseLong = [&](double seconds, const char* how) {
    if (config.allow_long_plans || seconds <= config.max_plan_duration) return;
    throw std::runtime_error(input + ": the drawing would take " + how + hours(seconds) + " (" +
                             std::to_string(plan.strokes.size()) + " strokes, " +
                             millimetres(penDownLength(plan.strokes)) + " mm pen down), more than the " +
                             hours(config.max_plan_duration) + " allowed" + kAllowLong);
  };
  refuseLong(penDownLength(plan.strokes) / config.timing.max_drawing_speed +
                 plan.pen_up_travel / config.timing.pen_up_speed,
             "at least ");
  plan.trajectory = timeStrokes(plan.strokes, config.timing);
  plan.figures = measureTrajectory(plan.trajectory);
  refuseLong(plan.figures.duration, "");
  return plan;
}

}  // namespace

StrokePlan planStrokes(const StrokeSource& source, const StrokePlanConfig& config) {
  return planSource(source, source.name(), config);
}

StrokePlan planStrokes(const std::string& input, const StrokePlanConfig& config) {
  // The text's own problems first (a bad shape), named as given.
  return planSource(strokeSource(input), input, config);
}

}  // namespace baxter
