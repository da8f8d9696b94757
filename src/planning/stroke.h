// Strokes: the pen-down polylines a drawing is made of, in the sheet frame,
// with the lengths and placements every stage of the stroke planner shares.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace baxter {

// One pen-down polyline, drawn from its first point to its last, in the
// sheet frame (x right, y down as read from the robot's side), metres. A
// closed stroke repeats its first point at the end.
struct Stroke {
  std::vector<Eigen::Vector2d> points;
};

// The length of the polyline, m.
double strokeLength(const Stroke& stroke);

// Whether the stroke ends where it starts (within the tolerance, m).
bool isClosed(const Stroke& stroke, double tolerance = 1e-9);

// The total pen-down length of the strokes, m.
double penDownLength(const std::vector<Stroke>& strokes);

// The pen-up travel in the sheet plane, m: from each stroke's last point to
// the next stroke's first, in the given order.
double penUpTravel(const std::vector<Stroke>& strokes);

// An axis-aligned box around points; empty until a point is added.
struct StrokeBounds {
  Eigen::Vector2d min = Eigen::Vector2d::Constant(1e300);
  Eigen::Vector2d max = Eigen::Vector2d::Constant(-1e300);
  bool empty() const { return min.x() > max.x(); }
  Eigen::Vector2d size() const { return empty() ? Eigen::Vector2d::Zero() : Eigen::Vector2d(max - min); }
  Eigen::Vector2d centre() const {
    return empty() ? Eigen::Vector2d::Zero() : Eigen::Vector2d((min + max) / 2);
  }
};

// The box around every point of the strokes.
StrokeBounds strokeBounds(const std::vector<Stroke>& strokes);

// Every point p becomes scale * p + offset.
std::vector<Stroke> scaleAndMoveStrokes(const std::vector<Stroke>& strokes, double scale,
                                        const Eigen::Vector2d& offset);

// A uniform scale and a move, p to scale * p + offset: where a stage puts
// its input on the sheet.
struct StrokePlacement {
  double scale = 1.0;
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();
};

// The placement fitStrokes applies: the strokes' bounds scaled uniformly to
// fit inside the box, their centre moved to centre. Throws as fitStrokes.
StrokePlacement fitPlacement(const std::vector<Stroke>& strokes, const Eigen::Vector2d& box,
                             const Eigen::Vector2d& centre);

// The strokes scaled uniformly so that their bounds fit inside the box
// (width, height; a height of zero or less constrains the width only), with
// the centre of the bounds moved to centre. Throws when the strokes have no
// extent to scale.
std::vector<Stroke> fitStrokes(const std::vector<Stroke>& strokes, const Eigen::Vector2d& box,
                               const Eigen::Vector2d& centre);

// The stroke drawn the other way round.
Stroke reversed(const Stroke& stroke);

}  // namespace baxter
