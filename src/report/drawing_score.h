// The one figure compare ranks controllers by: a declared combination of
// the measured drawing (its coverage, stray ink and distance from the
// expected lines) and of the pen force, instead of the thesis's match
// value, which is blind to scale and ranks broken drawings best.
#pragma once

#include <nlohmann/json.hpp>

namespace baxter {

// The score's definition as people read it (compare.md, compare.html, the
// metric table).
extern const char* const kDrawingScoreFormula;

// The worst and the best a score can be.
constexpr double kWorstDrawingScore = -2.5;
constexpr double kBestDrawingScore = 1.0;

// The score of one run's metrics.json: coverage - spurious_ink
// - min(chamfer_mm / 4 mm, 1) - (1 - pen_force_in_band_fraction) / 2. A
// figure that is missing or not finite (no picture, no ink) counts as its
// worst: coverage 0, spurious_ink 1, the chamfer term 1, in band 0. With
// the twin's truth (truth_coverage present) the true ink's figures stand
// for the camera's.
double drawingScore(const nlohmann::json& metrics);

}  // namespace baxter
