#include "planning/stroke.h"

#include <algorithm>
#include <stdexcept>

namespace baxter {

double strokeLength(const Stroke& stroke) {
  double length = 0.0;
  for (size_t i = 1; i < stroke.points.size(); ++i)
    length += (stroke.points[i] - stroke.points[i - 1]).norm();
  return length;
}

bool isClosed(const Stroke& stroke, double tolerance) {
  return stroke.points.size() > 2 && (stroke.points.front() - stroke.points.back()).norm() <= tolerance;
}

double penDownLength(const std::vector<Stroke>& strokes) {
  double length = 0.0;
  for (const Stroke& stroke : strokes) length += strokeLength(stroke);
  return length;
}

double penUpTravel(const std::vector<Stroke>& strokes) {
  double length = 0.0;
  for (size_t i = 1; i < strokes.size(); ++i) {
    if (strokes[i - 1].points.empty() || strokes[i].points.empty()) continue;
    length += (strokes[i].points.front() - strokes[i - 1].points.back()).norm();
  }
  return length;
}

StrokeBounds strokeBounds(const std::vector<Stroke>& strokes) {
  StrokeBounds bounds;
  for (const Stroke& stroke : strokes) {
    for (const Eigen::Vector2d& p : stroke.points) {
      bounds.min = bounds.min.cwiseMin(p);
      bounds.max = bounds.max.cwiseMax(p);
    }
  }
  return bounds;
}

std::vector<Stroke> scaleAndMoveStrokes(const std::vector<Stroke>& strokes, double scale,
                                        const Eigen::Vector2d& offset) {
  std::vector<Stroke> moved = strokes;
  for (Stroke& stroke : moved) {
    for (Eigen::Vector2d& p : stroke.points) p = scale * p + offset;
  }
  return moved;
}

StrokePlacement fitPlacement(const std::vector<Stroke>& strokes, const Eigen::Vector2d& box,
                             const Eigen::Vector2d& centre) {
  const StrokeBounds bounds = strokeBounds(strokes);
  const Eigen::Vector2d size = bounds.size();
  if (box.x() <= 0.0) throw std::runtime_error("fitting strokes: the width to fit must be positive");
  double scale = 1e300;
  if (size.x() > 0.0) scale = box.x() / size.x();
  if (box.y() > 0.0 && size.y() > 0.0) scale = std::min(scale, box.y() / size.y());
  // A vertical line has no width: only the height can size it, or the width
  // stands for the largest extent.
  if (size.x() <= 0.0 && size.y() > 0.0 && box.y() <= 0.0) scale = box.x() / size.y();
  if (scale >= 1e300) throw std::runtime_error("fitting strokes: the strokes have no extent to scale");
  return {scale, centre - scale * bounds.centre()};
}

std::vector<Stroke> fitStrokes(const std::vector<Stroke>& strokes, const Eigen::Vector2d& box,
                               const Eigen::Vector2d& centre) {
  const StrokePlacement placement = fitPlacement(strokes, box, centre);
  return scaleAndMoveStrokes(strokes, placement.scale, placement.offset);
}

Stroke reversed(const Stroke& stroke) {
  Stroke other = stroke;
  std::reverse(other.points.begin(), other.points.end());
  return other;
}

}  // namespace baxter
