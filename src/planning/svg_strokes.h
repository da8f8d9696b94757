// Strokes from SVG documents: every path and basic shape (path, line,
// polyline, polygon, rect, circle, ellipse) flattened into polylines within a
// tolerance, through SVG++ (Debian's libsvgpp-dev) and its XML parser.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "planning/stroke.h"

namespace baxter {

// The most an SVG document may hold, far beyond any drawing and far below
// what would exhaust the stack (the XML parser recurses once per level) or
// the memory: nesting depth, elements, |coordinate| in user units (also
// after the transforms) and points after flattening.
constexpr int kMaxSvgDepth = 256;
constexpr size_t kMaxSvgElements = 200000;
constexpr double kMaxSvgCoordinate = 1e6;
constexpr size_t kMaxSvgPoints = 5000000;

// The strokes of one SVG document at its own size: user units become metres
// at CSS's 96 px per inch (after the root's width, height and viewBox), with
// the origin at the page's upper-left corner and y down, as in SVG.
struct SvgStrokes {
  std::vector<Stroke> strokes;  // one per subpath, in document order
  // m, the page (the root viewport) in the same frame.
  Eigen::Vector2d page_origin = Eigen::Vector2d::Zero();
  Eigen::Vector2d page_size = Eigen::Vector2d::Zero();
  int skipped_text_elements = 0;  // text is not drawn: it would need a font
};

// Flattens an SVG document given as text. The polylines' points lie on the
// true curves and no chord strays further than tolerance (m, at the
// document's own size) from them. Throws std::runtime_error naming
// source_name: malformed XML, no <svg> root, a root of no size, nothing to
// draw, or one of the limits above exceeded.
SvgStrokes parseSvgStrokes(const std::string& svg_text, double tolerance, const std::string& source_name);

// The same for a file; throws naming the path when it cannot be read.
SvgStrokes loadSvgStrokes(const std::string& path, double tolerance);

}  // namespace baxter
