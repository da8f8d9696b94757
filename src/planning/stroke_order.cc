#include "planning/stroke_order.h"

#include <algorithm>
#include <limits>

namespace baxter {
namespace {

// The closed stroke entered (and left) at its vertex k.
Stroke enteredAt(const Stroke& closed, size_t k) {
  if (k == 0) return closed;
  const size_t ring = closed.points.size() - 1;  // the last point repeats the first
  Stroke rotated;
  rotated.points.reserve(closed.points.size());
  for (size_t i = 0; i < ring; ++i) rotated.points.push_back(closed.points[(k + i) % ring]);
  rotated.points.push_back(rotated.points.front());
  return rotated;
}

}  // namespace

OrderedStrokes orderStrokes(const std::vector<Stroke>& input, const StrokeOrderConfig& config) {
  OrderedStrokes result;
  result.pen_up_before = penUpTravel(input);
  std::vector<Stroke> strokes;
  for (const Stroke& stroke : input) {
    if (!stroke.points.empty()) strokes.push_back(stroke);
  }
  if (strokes.size() < 2) {
    result.strokes = strokes;
    result.pen_up_after = penUpTravel(strokes);
    return result;
  }

  // Nearest neighbour: from where the pen is, the closest way into any
  // stroke not drawn yet.
  Eigen::Vector2d pen = config.start ? *config.start : strokeBounds(strokes).min;
  std::vector<bool> drawn(strokes.size(), false);
  std::vector<Stroke> order;
  order.reserve(strokes.size());
  for (size_t count = 0; count < strokes.size(); ++count) {
    double best = std::numeric_limits<double>::infinity();
    size_t best_stroke = 0, best_vertex = 0;
    bool best_reversed = false;
    for (size_t s = 0; s < strokes.size(); ++s) {
      if (drawn[s]) continue;
      const auto& points = strokes[s].points;
      if (config.rotate_closed_strokes && isClosed(strokes[s])) {
        for (size_t k = 0; k + 1 < points.size(); ++k) {
          const double d = (points[k] - pen).squaredNorm();
          if (d < best) best = d, best_stroke = s, best_vertex = k, best_reversed = false;
        }
        continue;
      }
      const double to_start = (points.front() - pen).squaredNorm();
      const double to_end = (points.back() - pen).squaredNorm();
      if (to_start < best) best = to_start, best_stroke = s, best_vertex = 0, best_reversed = false;
      if (to_end < best && !isClosed(strokes[s]))
        best = to_end, best_stroke = s, best_vertex = 0, best_reversed = true;
    }
    drawn[best_stroke] = true;
    const Stroke& chosen = strokes[best_stroke];
    order.push_back(best_reversed      ? reversed(chosen)
                    : isClosed(chosen) ? enteredAt(chosen, best_vertex)
                                       : chosen);
    pen = order.back().points.back();
  }

  // 2-opt: reversing the run i..j swaps each stroke's ends and the run's
  // order, which changes only the two legs around the run.
  const size_t n = order.size();
  auto first = [&](size_t i) -> const Eigen::Vector2d& { return order[i].points.front(); };
  auto last = [&](size_t i) -> const Eigen::Vector2d& { return order[i].points.back(); };
  for (int pass = 0; pass < config.max_improvement_passes; ++pass) {
    bool improved = false;
    for (size_t i = 0; i < n; ++i) {
      for (size_t j = i; j < n; ++j) {
        double before = 0, after = 0;
        if (i > 0) {
          before += (first(i) - last(i - 1)).norm();
          after += (last(j) - last(i - 1)).norm();
        }
        if (j + 1 < n) {
          before += (first(j + 1) - last(j)).norm();
          after += (first(j + 1) - first(i)).norm();
        }
        if (after < before - 1e-12) {
          std::reverse(order.begin() + i, order.begin() + j + 1);
          for (size_t k = i; k <= j; ++k) {
            if (!isClosed(order[k])) std::reverse(order[k].points.begin(), order[k].points.end());
          }
          improved = true;
        }
      }
    }
    if (!improved) break;
  }
  // Heuristics can lose against a drawing whose order was already good.
  if (penUpTravel(order) > penUpTravel(strokes)) order = strokes;
  result.strokes = std::move(order);
  result.pen_up_after = penUpTravel(result.strokes);
  return result;
}

}  // namespace baxter
