// The built-in shapes of the thesis's experiments (METHOD.md §8) with exact
// geometry, in the thesis's stroke order, start points and directions:
// rectangle, circle, smiley, the tic-tac-toe board and its two marks.
// Sheet frame (x right, y down as read), metres; "clockwise" is as seen on
// the sheet.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "planning/stroke.h"

namespace baxter {

// Largest distance, m, of a polyline chord from the true arc in the shapes.
constexpr double kShapeArcTolerance = 1e-5;

// The largest size of a shape, mm: ten metres, far beyond any sheet.
constexpr double kMaxShapeMillimetres = 10000.0;

// A width x height rectangle, one closed stroke from the upper-left corner,
// clockwise.
std::vector<Stroke> rectangleShape(double width, double height,
                                   const Eigen::Vector2d& centre = Eigen::Vector2d::Zero());

// A circle, one closed stroke from its leftmost point, clockwise.
std::vector<Stroke> circleShape(double diameter, const Eigen::Vector2d& centre = Eigen::Vector2d::Zero(),
                                double tolerance = kShapeArcTolerance);

// A smiley of the given outer diameter: the face (as circleShape), then the
// left and the right eye (upper half circles, left to right), then the
// mouth (a lower half circle, left to right).
std::vector<Stroke> smileyShape(double diameter = 0.20,
                                const Eigen::Vector2d& centre = Eigen::Vector2d::Zero(),
                                double tolerance = kShapeArcTolerance);

// A tic-tac-toe board: a square of three by three cells on the sheet.
struct TicTacToeBoard {
  double size = 0.15;                                // m, side of the whole board
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // m, sheet frame
  // The side of one cell, m.
  double cellSize() const { return size / 3; }
  // The centre of a cell; row 0 is the top, column 0 the left.
  Eigen::Vector2d cellCentre(int row, int column) const;
  // The side of a mark drawn in a cell, m: 60 % of the cell.
  double markSize() const { return 0.6 * cellSize(); }
};

// The board's four lines: the two vertical ones (left first, each drawn top
// to bottom), then the two horizontal ones (top first, each left to right).
std::vector<Stroke> boardShape(const TicTacToeBoard& board);

// A cross of the given side: the diagonal from the upper-left corner down to
// the lower-right, then the one from the upper-right down to the lower-left.
std::vector<Stroke> crossShape(double size, const Eigen::Vector2d& centre = Eigen::Vector2d::Zero());

// The game's circle mark of the given diameter, drawn as circleShape.
std::vector<Stroke> circleMarkShape(double size, const Eigen::Vector2d& centre = Eigen::Vector2d::Zero(),
                                    double tolerance = kShapeArcTolerance);

// The built-in shapes by kind.
enum class ShapeKind { kRectangle, kCircle, kSmiley, kBoard, kCross, kCircleMark };

// A built-in shape with its size: what a scenario's input names, or the
// text form below parsed.
struct ShapeSpec {
  ShapeKind kind = ShapeKind::kSmiley;
  double width = 0.0;   // m, the rectangle's width; 0: the default
  double height = 0.0;  // m, the rectangle's height; 0: the default
  double size = 0.0;    // m, diameter or side of every other shape; 0: the default
  // A mark (cross or circle mark) in a cell of a 150 mm board: row and
  // column 1 to 3, or 0 for a mark of its own size at the centre.
  int row = 0, column = 0;
};

// The spec in the text form below ("shape:circle:100"), for messages.
std::string shapeSpecText(const ShapeSpec& spec);

// The text form parsed; throws std::runtime_error naming the text and what is
// wrong with it.
ShapeSpec parseShapeSpec(const std::string& text);

// The strokes of a shape, centred at centre. Throws std::runtime_error naming
// the spec (as shapeSpecText) and what is wrong with it.
std::vector<Stroke> shapeStrokes(const ShapeSpec& spec,
                                 const Eigen::Vector2d& centre = Eigen::Vector2d::Zero());

// The shape's true curves, as shapeStrokes places them, with no two
// neighbouring points farther apart than max_spacing (m): arcs sampled on
// the arc, straight segments divided. Throws as shapeStrokes, and for a
// spacing under 1 um.
std::vector<Stroke> shapeCurves(const ShapeSpec& spec, const Eigen::Vector2d& centre, double max_spacing);

// The strokes of a shape given as text (the command line's and the
// scenarios' syntax, sizes in millimetres), centred at centre:
//   shape:rectangle[:WxH]     default 300x150
//   shape:circle[:D]          default 100
//   shape:smiley[:D]          default 200
//   shape:board[:S]           default 150
//   shape:cross[:S]           default 30
//   shape:circle-mark[:S]     default 30
//   shape:cross@ROW,COL and shape:circle-mark@ROW,COL: the mark in a cell
//   (rows 1-3 top to bottom, columns 1-3 left to right) of a 150 mm board.
// Throws std::runtime_error naming the spec and what is wrong with it.
// shapeStrokes(parseShapeSpec(spec), centre).
std::vector<Stroke> shapeFromSpec(const std::string& spec,
                                  const Eigen::Vector2d& centre = Eigen::Vector2d::Zero());

// Whether the text names a built-in shape (starts with "shape:").
bool isShapeSpec(const std::string& text);

// The syntax of shapeFromSpec, for help texts; inline, so that a program's
// help needs nothing of the core's libraries.
inline std::string shapeSpecHelp() {
  return "shape:rectangle[:WxH] (default 300x150), shape:circle[:D] (100), shape:smiley[:D] (200), "
         "shape:board[:S] (150), shape:cross[:S] (30), shape:circle-mark[:S] (30), "
         "shape:cross@ROW,COL or shape:circle-mark@ROW,COL (the mark in a cell of a 150 mm board, "
         "rows 1-3 from the top, columns 1-3 from the left); sizes in millimetres";
}

}  // namespace baxter
