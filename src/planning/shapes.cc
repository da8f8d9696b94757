#include "planning/shapes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace baxter {
namespace {

// Chords per full turn so that none strays more than tolerance from a
// circle of the given radius; a multiple of four, so that the leftmost,
// topmost, rightmost and lowest points are vertices (and half circles end
// and peak on vertices).
int chordsPerTurn(double radius, double tolerance) {
  const double step = 2 * std::acos(std::max(-1.0, 1.0 - tolerance / radius));
  const int chords = std::max(8, static_cast<int>(std::ceil(2 * M_PI / step)));
  return (chords + 3) / 4 * 4;
}

constexpr double kAnySpacing = std::numeric_limits<double>::infinity();

// The arc centre + radius (cos a, sin a) for a from `from` to `to` (rad, in
// the sheet's y-down frame, so increasing a turns clockwise as seen), with
// chords also no longer than max_spacing (m).
Stroke arc(const Eigen::Vector2d& centre, double radius, double from, double to, double tolerance,
           double max_spacing = kAnySpacing) {
  const int n = std::max(
      {2, static_cast<int>(std::ceil(chordsPerTurn(radius, tolerance) * std::abs(to - from) / (2 * M_PI))),
       static_cast<int>(std::ceil(radius * std::abs(to - from) / max_spacing))});
  Stroke stroke;
  for (int i = 0; i <= n; ++i) {
    const double a = from + (to - from) * i / n;
    stroke.points.push_back(centre + radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return stroke;
}

// Beyond kMaxShapeMillimetres no shape fits a sheet, and its chord count
// would grow without bound.
void requirePositive(double value, const std::string& what) {
  if (!(value > 0.0) || !(value <= kMaxShapeMillimetres / 1000.0)) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    throw std::runtime_error(what + " must be positive and at most " +
                             std::to_string(static_cast<int>(kMaxShapeMillimetres / 1000.0)) + " m, not " +
                             text);
  }
}

}  // namespace

std::vector<Stroke> rectangleShape(double width, double height, const Eigen::Vector2d& centre) {
  requirePositive(width, "rectangle: the width");
  requirePositive(height, "rectangle: the height");
  const double x = width / 2, y = height / 2;
  Stroke stroke;
  stroke.points = {centre + Eigen::Vector2d(-x, -y), centre + Eigen::Vector2d(x, -y),
                   centre + Eigen::Vector2d(x, y), centre + Eigen::Vector2d(-x, y),
                   centre + Eigen::Vector2d(-x, -y)};
  return {stroke};
}

namespace {

std::vector<Stroke> circleCurve(double diameter, const Eigen::Vector2d& centre, double tolerance,
                                double max_spacing) {
  requirePositive(diameter, "circle: the diameter");
  Stroke stroke = arc(centre, diameter / 2, M_PI, 3 * M_PI, tolerance, max_spacing);
  stroke.points.back() = stroke.points.front();  // exactly closed
  return {stroke};
}

std::vector<Stroke> smileyCurves(double diameter, const Eigen::Vector2d& centre, double tolerance,
                                 double max_spacing) {
  requirePositive(diameter, "smiley: the diameter");
  std::vector<Stroke> strokes = circleCurve(diameter, centre, tolerance, max_spacing);
  const double eye_radius = 0.07 * diameter;
  for (const double side : {-1.0, 1.0}) {
    const Eigen::Vector2d eye = centre + diameter * Eigen::Vector2d(0.17 * side, -0.10);
    strokes.push_back(arc(eye, eye_radius, M_PI, 2 * M_PI, tolerance, max_spacing));  // over the top
  }
  const Eigen::Vector2d mouth = centre + diameter * Eigen::Vector2d(0.0, 0.05);
  strokes.push_back(arc(mouth, 0.25 * diameter, M_PI, 0.0, tolerance, max_spacing));  // through the bottom
  return strokes;
}

}  // namespace

std::vector<Stroke> circleShape(double diameter, const Eigen::Vector2d& centre, double tolerance) {
  return circleCurve(diameter, centre, tolerance, kAnySpacing);
}

std::vector<Stroke> smileyShape(double diameter, const Eigen::Vector2d& centre, double tolerance) {
  return smileyCurves(diameter, centre, tolerance, kAnySpacing);
}

Eigen::Vector2d TicTacToeBoard::cellCentre(int row, int column) const {
  if (row < 0 || row > 2 || column < 0 || column > 2) {
    throw std::runtime_error("tic-tac-toe: no cell at row " + std::to_string(row) + ", column " +
                             std::to_string(column) + " (0 to 2 each)");
  }
  return centre + cellSize() * Eigen::Vector2d(column - 1, row - 1);
}

std::vector<Stroke> boardShape(const TicTacToeBoard& board) {
  requirePositive(board.size, "board: the size");
  const double half = board.size / 2, line = board.size / 6;
  std::vector<Stroke> strokes;
  for (const double x : {-line, line}) {
    strokes.push_back({{board.centre + Eigen::Vector2d(x, -half), board.centre + Eigen::Vector2d(x, half)}});
  }
  for (const double y : {-line, line}) {
    strokes.push_back({{board.centre + Eigen::Vector2d(-half, y), board.centre + Eigen::Vector2d(half, y)}});
  }
  return strokes;
}

std::vector<Stroke> crossShape(double size, const Eigen::Vector2d& centre) {
  requirePositive(size, "cross: the size");
  const double h = size / 2;
  return {Stroke{{centre + Eigen::Vector2d(-h, -h), centre + Eigen::Vector2d(h, h)}},
          Stroke{{centre + Eigen::Vector2d(h, -h), centre + Eigen::Vector2d(-h, h)}}};
}

std::vector<Stroke> circleMarkShape(double size, const Eigen::Vector2d& centre, double tolerance) {
  return circleShape(size, centre, tolerance);
}

bool isShapeSpec(const std::string& text) { return text.rfind("shape:", 0) == 0; }

namespace {

struct ShapeName {
  ShapeKind kind;
  const char* name;
};
constexpr ShapeName kShapeNames[] = {
    {ShapeKind::kRectangle, "rectangle"}, {ShapeKind::kCircle, "circle"},
    {ShapeKind::kSmiley, "smiley"},       {ShapeKind::kBoard, "board"},
    {ShapeKind::kCross, "cross"},         {ShapeKind::kCircleMark, "circle-mark"}};

const char* shapeName(ShapeKind kind) {
  for (const ShapeName& n : kShapeNames)
    if (n.kind == kind) return n.name;
  return "?";
}

}  // namespace

std::string shapeSpecText(const ShapeSpec& spec) {
  std::string text = std::string("shape:") + shapeName(spec.kind);
  auto millimetres = [](double metres) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", metres * 1000.0);
    return std::string(buffer);
  };
  if (spec.row > 0) return text + "@" + std::to_string(spec.row) + "," + std::to_string(spec.column);
  if (spec.kind == ShapeKind::kRectangle) {
    if (spec.width > 0 || spec.height > 0)
      text += ":" + millimetres(spec.width > 0 ? spec.width : 0.300) + "x" +
              millimetres(spec.height > 0 ? spec.height : 0.150);
  } else if (spec.size > 0) {
    text += ":" + millimetres(spec.size);
  }
  return text;
}

ShapeSpec parseShapeSpec(const std::string& spec) {
  if (!isShapeSpec(spec)) throw std::runtime_error(spec + ": not a shape (a shape starts with \"shape:\")");
  std::string rest = spec.substr(6);
  auto fail = [&](const std::string& what) -> std::runtime_error {
    return std::runtime_error(spec + ": " + what + " (shapes: " + shapeSpecHelp() + ")");
  };
  ShapeSpec parsed;
  // An optional @ROW,COL puts a game mark in a cell.
  int row = -1, column = -1;
  const size_t at = rest.find('@');
  if (at != std::string::npos) {
    char extra = 0;
    if (std::sscanf(rest.c_str() + at + 1, "%d,%d%c", &row, &column, &extra) != 2 || row < 1 || row > 3 ||
        column < 1 || column > 3) {
      throw fail("the cell must be @ROW,COL with rows and columns 1 to 3");
    }
    rest = rest.substr(0, at);
  }
  const size_t colon = rest.find(':');
  std::string name = rest.substr(0, colon);
  if (name == "circle_mark") name = "circle-mark";  // the scenarios' spelling
  const std::string size = colon == std::string::npos ? "" : rest.substr(colon + 1);
  auto millimetres = [&](double fallback) {
    if (size.empty()) return fallback / 1000.0;
    char* end = nullptr;
    const double value = std::strtod(size.c_str(), &end);
    if (end == size.c_str() || *end != '\0' || !(value > 0) || !(value <= kMaxShapeMillimetres)) {
      throw fail("the size \"" + size + "\" is not a positive number of millimetres up to " +
                 std::to_string(static_cast<int>(kMaxShapeMillimetres)));
    }
    return value / 1000.0;
  };
  bool known = false;
  for (const ShapeName& n : kShapeNames) {
    if (name == n.name) {
      parsed.kind = n.kind;
      known = true;
    }
  }
  if (!known) throw fail("no shape called \"" + name + "\"");
  const bool mark = parsed.kind == ShapeKind::kCross || parsed.kind == ShapeKind::kCircleMark;
  if (row > 0 && !mark) throw fail("only cross and circle-mark go in a cell");
  if (row > 0 && !size.empty()) throw fail("a mark in a cell takes its size from the cell");
  if (row > 0) {
    parsed.row = row;
    parsed.column = column;
    return parsed;
  }
  switch (parsed.kind) {
    case ShapeKind::kRectangle: {
      double width = 300, height = 150;
      if (!size.empty()) {
        char extra = 0;
        if (std::sscanf(size.c_str(), "%lfx%lf%c", &width, &height, &extra) != 2 || !(width > 0) ||
            !(height > 0) || !(width <= kMaxShapeMillimetres) || !(height <= kMaxShapeMillimetres)) {
          throw fail("the size must be WxH in millimetres, each positive and up to " +
                     std::to_string(static_cast<int>(kMaxShapeMillimetres)) +
                     ", e.g. shape:rectangle:300x150");
        }
      }
      parsed.width = width / 1000.0;
      parsed.height = height / 1000.0;
      break;
    }
    case ShapeKind::kCircle:
      parsed.size = millimetres(100);
      break;
    case ShapeKind::kSmiley:
      parsed.size = millimetres(200);
      break;
    case ShapeKind::kBoard:
      parsed.size = millimetres(150);
      break;
    case ShapeKind::kCross:
    case ShapeKind::kCircleMark:
      parsed.size = millimetres(30);
      break;
  }
  return parsed;
}

namespace {

// The shape with its arcs' chords at most max_spacing long (m); its
// straight segments as they are.
std::vector<Stroke> shapeWithSpacing(const ShapeSpec& spec, const Eigen::Vector2d& centre,
                                     double max_spacing) {
  auto fail = [&](const std::string& what) -> std::runtime_error {
    return std::runtime_error(shapeSpecText(spec) + ": " + what + " (shapes: " + shapeSpecHelp() + ")");
  };
  const bool mark = spec.kind == ShapeKind::kCross || spec.kind == ShapeKind::kCircleMark;
  if (spec.row != 0 || spec.column != 0) {
    if (!mark) throw fail("only cross and circle-mark go in a cell");
    if (spec.row < 1 || spec.row > 3 || spec.column < 1 || spec.column > 3)
      throw fail("the cell must be @ROW,COL with rows and columns 1 to 3");
  }
  if (!centre.allFinite()) throw fail("the centre is not a finite point");
  auto orDefault = [](double value, double fallback) { return value > 0 ? value : fallback; };
  TicTacToeBoard board;
  board.centre = centre;
  switch (spec.kind) {
    case ShapeKind::kRectangle:
      return rectangleShape(orDefault(spec.width, 0.300), orDefault(spec.height, 0.150), centre);
    case ShapeKind::kCircle:
      return circleCurve(orDefault(spec.size, 0.100), centre, kShapeArcTolerance, max_spacing);
    case ShapeKind::kSmiley:
      return smileyCurves(orDefault(spec.size, 0.200), centre, kShapeArcTolerance, max_spacing);
    case ShapeKind::kBoard:
      board.size = orDefault(spec.size, 0.150);
      return boardShape(board);
    case ShapeKind::kCross:
      if (spec.row > 0) return crossShape(board.markSize(), board.cellCentre(spec.row - 1, spec.column - 1));
      return crossShape(orDefault(spec.size, 0.030), centre);
    case ShapeKind::kCircleMark:
      if (spec.row > 0)
        return circleCurve(board.markSize(), board.cellCentre(spec.row - 1, spec.column - 1),
                           kShapeArcTolerance, max_spacing);
      return circleCurve(orDefault(spec.size, 0.030), centre, kShapeArcTolerance, max_spacing);
  }
  throw fail("no such shape");
}

}  // namespace

std::vector<Stroke> shapeStrokes(const ShapeSpec& spec, const Eigen::Vector2d& centre) {
  return shapeWithSpacing(spec, centre, kAnySpacing);
}

std::vector<Stroke> shapeCurves(const ShapeSpec& spec, const Eigen::Vector2d& centre, double max_spacing) {
  if (!(max_spacing >= 1e-6)) {
    throw std::runtime_error(shapeSpecText(spec) +
                             ": the spacing of the curves' points must be at least 1 um");
  }
  std::vector<Stroke> curves = shapeWithSpacing(spec, centre, max_spacing);
  // Straight segments are exact at any point along them.
  for (Stroke& curve : curves) {
    std::vector<Eigen::Vector2d> points;
    for (size_t i = 0; i < curve.points.size(); ++i) {
      if (i > 0) {
        const Eigen::Vector2d a = curve.points[i - 1], b = curve.points[i];
        const int n = static_cast<int>(std::ceil((b - a).norm() / max_spacing));
        for (int k = 1; k < n; ++k) points.push_back(a + (b - a) * k / n);
      }
      points.push_back(curve.points[i]);
    }
    curve.points = std::move(points);
  }
  return curves;
}

std::vector<Stroke> shapeFromSpec(const std::string& spec, const Eigen::Vector2d& centre) {
  const ShapeSpec parsed = parseShapeSpec(spec);
  if (!centre.allFinite()) {
    throw std::runtime_error(spec + ": the centre is not a finite point (shapes: " + shapeSpecHelp() + ")");
  }
  return shapeStrokes(parsed, centre);
}

}  // namespace baxter
