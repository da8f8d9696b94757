#include "report/drawing_score.h"

#include <algorithm>
#include <cmath>

namespace baxter {

const char* const kDrawingScoreFormula =
    "score = coverage - spurious_ink - min(chamfer_mm / 4 mm, 1) - (1 - pen_force_in_band_fraction) / 2 "
    "(from -2.5 to 1, higher is better; in the twin the true ink's truth_coverage, truth_spurious_ink and "
    "truth_chamfer_mm, on the robot the camera's; a figure that could not be measured counts as its worst)";

namespace {

// The metric's value, or `worst` when it is missing or not finite.
double valueOr(const nlohmann::json& m, const char* key, double worst) {
  if (!m.contains(key) || !m[key].is_number()) return worst;
  const double v = m[key].get<double>();
  return std::isfinite(v) ? v : worst;
}

// mm: the chamfer distance that costs as much as a drawing with no ink on
// its lines, two pen widths (the expected pictures' 2 mm stroke).
constexpr double kChamferScale = 4.0;

}  // namespace

double drawingScore(const nlohmann::json& m) {
  // Coverage and stray ink weigh alike: a missing line and a line where
  // none belongs spoil a drawing as much. The chamfer term ranks drawings
  // that are near their lines but off by millimetres, capped so that one
  // wild run counts as lost and no worse. The force in band weighs half:
  // it is how the drawing was made, not what it shows.
  // The twin judges by its true ink; the robot has only its camera.
  const bool truth = m.contains("truth_coverage");
  const double coverage = valueOr(m, truth ? "truth_coverage" : "coverage", 0.0);
  const double spurious = valueOr(m, truth ? "truth_spurious_ink" : "spurious_ink", 1.0);
  const double chamfer =
      std::min(valueOr(m, truth ? "truth_chamfer_mm" : "chamfer_mm", kChamferScale) / kChamferScale, 1.0);
  const double in_band = valueOr(m, "pen_force_in_band_fraction", 0.0);
  return coverage - spurious - chamfer - (1.0 - in_band) / 2;
}

}  // namespace baxter
