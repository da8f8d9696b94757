// The order in which strokes are drawn and the direction of each, chosen to
// shorten the pen-up travel between them, as pen-plotter tools do: nearest
// neighbour first (in a grid, so that tens of thousands of strokes order in
// well under a second), then 2-opt (reversing runs of strokes) within a
// bounded amount of work.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "planning/stroke.h"

namespace baxter {

// Parameters of the ordering.
struct StrokeOrderConfig {
  // Where the pen is before the first stroke (sheet frame, m); unset: the
  // upper-left corner of the strokes' bounds, where one starts reading.
  std::optional<Eigen::Vector2d> start;
  // A closed stroke may be entered at any of its vertices.
  bool rotate_closed_strokes = true;
  // Passes of 2-opt over the whole order.
  int max_improvement_passes = 30;
  // Runs tried per pass of 2-opt: a pass tries every run of n strokes up to
  // this many (n^2 / 2 for n up to its square root), then runs of at most
  // max_improvement_work / n strokes, so that large drawings stay fast.
  long max_improvement_work = 2000000;
};

// Strokes in their new order, with the pen-up travel (penUpTravel, m)
// before and after.
struct OrderedStrokes {
  std::vector<Stroke> strokes;
  double pen_up_before = 0.0;
  double pen_up_after = 0.0;
};

// The same strokes, reordered and turned so that the pen travels less
// between them; no stroke's shape changes. Closed strokes keep their
// direction (only their entry point moves).
OrderedStrokes orderStrokes(const std::vector<Stroke>& strokes, const StrokeOrderConfig& config = {});

}  // namespace baxter
