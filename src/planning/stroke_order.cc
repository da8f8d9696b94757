#include "planning/stroke_order.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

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

// One way into a stroke: its start, its end (drawn reversed), or a vertex
// of a closed stroke. way is the order of the ways within the stroke.
struct EntryPoint {
  Eigen::Vector2d point;
  size_t stroke = 0;
  size_t vertex = 0;  // closed strokes: where it is entered
  bool reversed = false;
  size_t way() const { return reversed ? 1 : vertex; }
};

// The ways into the strokes not drawn yet, in square cells of about two
// ways each, searched ring by ring around the pen; rebuilt coarser as the
// strokes are drawn, so that a search never wades through emptied cells.
class EntryGrid {
 public:
  EntryGrid(const std::vector<EntryPoint>& entries, const std::vector<bool>& drawn)
      : entries_(entries), drawn_(drawn) {
    live_.resize(entries.size());
    for (size_t i = 0; i < entries.size(); ++i) live_[i] = i;
    build();
  }

  // The nearest way into a stroke not drawn yet; ties go to the lowest
  // stroke, then the lowest way, as a scan in order would give.
  const EntryPoint& nearest(const Eigen::Vector2d& pen) {
    if (live_count_ * 4 < live_.size()) build();
    const long cx = cellOf(pen.x(), origin_.x()), cy = cellOf(pen.y(), origin_.y());
    const EntryPoint* best = nullptr;
    double best_d = std::numeric_limits<double>::infinity();
    auto visit = [&](long x, long y) {
      for (const size_t e : cells_[static_cast<size_t>(y * columns_ + x)]) {
        const EntryPoint& entry = entries_[e];
        if (drawn_[entry.stroke]) continue;
        const double d = (entry.point - pen).squaredNorm();
        if (d < best_d || (d == best_d && (entry.stroke < best->stroke ||
                                           (entry.stroke == best->stroke && entry.way() < best->way())))) {
          best_d = d, best = &entry;
        }
      }
    };
    // Rings of cells around the pen's, from the first that meets the grid.
    const long first = std::max({0L, -cx, cx - (columns_ - 1), -cy, cy - (rows_ - 1)});
    const long last = std::max({cx, columns_ - 1 - cx, cy, rows_ - 1 - cy, 0L});
    for (long ring = first; ring <= last; ++ring) {
      const long x0 = std::max(0L, cx - ring), x1 = std::min(columns_ - 1, cx + ring);
      const long y0 = std::max(0L, cy - ring), y1 = std::min(rows_ - 1, cy + ring);
      for (long y = y0; y <= y1; ++y) {
        if (y == cy - ring || y == cy + ring) {
          for (long x = x0; x <= x1; ++x) visit(x, y);
        } else {
          if (cx - ring >= 0 && cx - ring < columns_) visit(cx - ring, y);
          if (ring > 0 && cx + ring >= 0 && cx + ring < columns_) visit(cx + ring, y);
        }
      }
      // Every way in the rings beyond is at least ring cells away (one cell
      // of slack for rounding at the cells' edges).
      const double clear = static_cast<double>(ring - 1) * cell_;
      if (best && ring >= 1 && best_d < clear * clear) break;
    }
    return *best;
  }

  // The ways into a stroke just drawn no longer count.
  void strokeDrawn(const Stroke& stroke, bool rotate_closed) {
    const size_t ways = rotate_closed && isClosed(stroke) ? stroke.points.size() - 1
                        : isClosed(stroke)                ? 1
                                                          : 2;
    live_count_ -= std::min(live_count_, ways);
  }

 private:
  long cellOf(double value, double origin) const {
    const double c = std::floor((value - origin) / cell_);
    return static_cast<long>(std::clamp(c, -1e9, 1e9));
  }

  void build() {
    std::vector<size_t> still;
    for (const size_t e : live_) {
      if (!drawn_[entries_[e].stroke]) still.push_back(e);
    }
    live_ = std::move(still);
    live_count_ = live_.size();
    Eigen::Vector2d low = Eigen::Vector2d::Constant(1e300), high = Eigen::Vector2d::Constant(-1e300);
    for (const size_t e : live_) {
      low = low.cwiseMin(entries_[e].point);
      high = high.cwiseMax(entries_[e].point);
    }
    if (live_.empty()) low = high = Eigen::Vector2d::Zero();
    const Eigen::Vector2d extent = high - low;
    const double count = static_cast<double>(std::max<size_t>(1, live_.size()));
    // Not finer than a millionth of the coordinates, so that a pen's cell
    // index stays small wherever it is.
    const double magnitude = std::max(low.cwiseAbs().maxCoeff(), high.cwiseAbs().maxCoeff());
    cell_ = std::max({std::sqrt(extent.x() * extent.y() * 2 / count), extent.maxCoeff() * 2 / count,
                      1e-6 * magnitude, 1e-12});
    origin_ = low;
    columns_ = cellOf(high.x(), low.x()) + 1;
    rows_ = cellOf(high.y(), low.y()) + 1;
    cells_.assign(static_cast<size_t>(columns_ * rows_), {});
    for (const size_t e : live_) {
      const long x = std::clamp(cellOf(entries_[e].point.x(), origin_.x()), 0L, columns_ - 1);
      const long y = std::clamp(cellOf(entries_[e].point.y(), origin_.y()), 0L, rows_ - 1);
      cells_[static_cast<size_t>(y * columns_ + x)].push_back(e);
    }
  }

  const std::vector<EntryPoint>& entries_;
  const std::vector<bool>& drawn_;
  std::vector<size_t> live_;  // the ways in the grid, some perhaps drawn since
  size_t live_count_ = 0;     // those not drawn
  std::vector<std::vector<size_t>> cells_;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  double cell_ = 1.0;
  long columns_ = 1, rows_ = 1;
};

}  // namespace

OrderedStrokes orderStrokes(const std::vector<Stroke>& input, const StrokeOrderConfig& config) {
  OrderedStrokes result;
  result.pen_up_before = penUpTravel(input);
  std::vector<Stroke> strokes;
  for (const Stroke& stroke : input) {
    for (const Eigen::Vector2d& p : stroke.points) {
      if (!p.allFinite()) throw std::runtime_error("ordering strokes: a point is not a finite number");
    }
    if (!stroke.points.empty()) strokes.push_back(stroke);
  }
  if (strokes.size() < 2) {
    result.strokes = strokes;
    result.pen_up_after = penUpTravel(strokes);
    return result;
  }

  // Nearest neighbour: from where the pen is, the closest way into any
  // stroke not drawn yet (ties to the first stroke, then its first way in),
  // found in a grid of the ways in.
  Eigen::Vector2d pen = config.start ? *config.start : strokeBounds(strokes).min;
  std::vector<EntryPoint> entries;
  for (size_t s = 0; s < strokes.size(); ++s) {
    const auto& points = strokes[s].points;
    if (config.rotate_closed_strokes && isClosed(strokes[s])) {
      for (size_t k = 0; k + 1 < points.size(); ++k) entries.push_back({points[k], s, k, false});
      continue;
    }
    entries.push_back({points.front(), s, 0, false});
    if (!isClosed(strokes[s])) entries.push_back({points.back(), s, 1, true});
  }
  std::vector<bool> drawn(strokes.size(), false);
  EntryGrid grid(entries, drawn);
  std::vector<Stroke> order;
  order.reserve(strokes.size());
  for (size_t count = 0; count < strokes.size(); ++count) {
    const EntryPoint& best = grid.nearest(pen);
    drawn[best.stroke] = true;
    grid.strokeDrawn(strokes[best.stroke], config.rotate_closed_strokes);
    const Stroke& chosen = strokes[best.stroke];
    order.push_back(best.reversed      ? reversed(chosen)
                    : isClosed(chosen) ? enteredAt(chosen, best.vertex)
                                       : chosen);
    pen = order.back().points.back();
  }

  // 2-opt: reversing the run i..j swaps each stroke's ends and the run's
  // order, which changes only the two legs around the run.
  const size_t n = order.size();
  auto first = [&](size_t i) -> const Eigen::Vector2d& { return order[i].points.front(); };
  auto last = [&](size_t i) -> const Eigen::Vector2d& { return order[i].points.back(); };
  // Runs of at most `span` strokes keep a pass within the work bound; a
  // small drawing tries every run.
  const size_t work = static_cast<size_t>(std::max<long>(1, config.max_improvement_work));
  const size_t span = std::max<size_t>(1, std::min(n, work / n));
  for (int pass = 0; pass < config.max_improvement_passes; ++pass) {
    bool improved = false;
    for (size_t i = 0; i < n; ++i) {
      for (size_t j = i; j < n && j - i < span; ++j) {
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
