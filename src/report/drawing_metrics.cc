#include "report/drawing_metrics.h"

#include <algorithm>
#include <cmath>

#include "report/metric_table.h"

namespace baxter {

namespace {

double finiteOrNan(double v) { return std::isfinite(v) ? v : std::nan(""); }

// The fraction of each stroke's time, from its first contact to its end,
// with the pen force inside the band.
double forceInBandFraction(const std::vector<SessionTick>& log, const ForceBand& band, bool truth) {
  int inside = 0, counted = 0, stroke = -2;
  bool touched = false;
  for (const SessionTick& tick : log) {
    if (!tick.drawing) {
      stroke = -2;
      continue;
    }
    if (tick.stroke != stroke) {
      stroke = tick.stroke;
      touched = false;
    }
    const double force = truth ? tick.true_force : tick.normal_force;
    if (!touched && force <= 0.0) continue;
    touched = true;
    ++counted;
    if (band.contains(force)) ++inside;
  }
  return counted ? static_cast<double>(inside) / counted : 0.0;
}

// The break figures of one view, under prefix ("" the camera's, "truth_").
void addBreaks(nlohmann::json& m, const std::string& prefix, const StrokeBreakSummary& b) {
  m[prefix + "stroke_coverage"] = b.length_mm > 0 ? 1.0 - b.missing_fraction : 0.0;
  m[prefix + "breaks"] = b.breaks;
  m[prefix + "missing_mm"] = b.missing_mm;
  m[prefix + "missing_fraction"] = b.missing_fraction;
  m[prefix + "longest_break_mm"] = b.longest_break_mm;
  m[prefix + "landing_missing_mm"] = b.landing_missing_mm;
  m[prefix + "corner_distance_max_mm"] = b.max_corner_distance_mm;
  m[prefix + "corner_distance_mean_mm"] = b.mean_corner_distance_mm;
  m[prefix + "overshoot_max_mm"] = b.max_overshoot_mm;
  m[prefix + "overshoot_mean_mm"] = b.mean_overshoot_mm;
  nlohmann::json strokes = nlohmann::json::array();
  for (const StrokeBreakFigures& f : b.strokes) {
    strokes.push_back({{"stroke", f.stroke + 1},
                       {"length_mm", f.length_mm},
                       {"breaks", f.breaks},
                       {"missing_mm", f.missing_mm},
                       {"longest_break_mm", f.longest_break_mm},
                       {"landing_missing_mm", f.landing_missing_mm},
                       {"corner_distance_mm", f.corner_distance_mm},
                       {"start_overshoot_mm", f.start_overshoot_mm},
                       {"end_overshoot_mm", f.end_overshoot_mm}});
  }
  m[prefix + "per_stroke"] = strokes;
}

}  // namespace

nlohmann::json drawingMetrics(const SessionResult& result, const RunContext& context) {
  nlohmann::json m;
  const DrawingComparison& drawn = result.expected_vs_drawn;
  const DrawingComparison& planned = result.expected_vs_planned;
  m["completed"] = result.completed;
  if (!result.completed) m["stop_reason"] = result.stop_reason;
  m["match_expected_planned"] = finiteOrNan(planned.match);
  m["match_expected_drawn"] = finiteOrNan(drawn.match);
  m["chamfer_mm"] = finiteOrNan(drawn.chamfer_mm);
  m["p95_distance_mm"] = finiteOrNan(drawn.p95_distance_mm);
  m["coverage"] = drawn.coverage;
  m["spurious_ink"] = drawn.spurious_ink;
  m["planned_chamfer_mm"] = finiteOrNan(planned.chamfer_mm);
  m["planned_coverage"] = planned.coverage;
  m["interrupted"] = result.interrupted_by != 0;
  if (!result.camera_after.image.empty()) addBreaks(m, "", result.drawn_breaks);
  if (!result.truth.ink.empty()) {
    // The twin's true ink, at truth_px_per_mm: what the twin is judged by.
    const DrawingComparison& t = result.expected_vs_truth;
    m["truth_px_per_mm"] = result.truth_view.px_per_mm;
    m["truth_match_expected_drawn"] = finiteOrNan(t.match);
    m["truth_chamfer_mm"] = finiteOrNan(t.chamfer_mm);
    m["truth_p95_distance_mm"] = finiteOrNan(t.p95_distance_mm);
    m["truth_coverage"] = t.coverage;
    m["truth_spurious_ink"] = t.spurious_ink;
    addBreaks(m, "truth_", result.truth_breaks);
  }
  if (result.camera_after.image.empty()) {
    // No picture of the drawing (the session stopped before it): nothing
    // drawn can be measured.
    for (const MetricInfo& metric : metricTable()) {
      if (metric.from_drawn_picture) m[metric.name] = nullptr;
    }
  }
  if (context.have_truth) {
    const Eigen::Isometry3d& truth = context.true_rMo;
    const Eigen::Isometry3d& estimate = result.sheet.rMo;
    m["plane_position_error_mm"] = (estimate.translation() - truth.translation()).norm() * 1000;
    const double cosine = std::min(1.0, std::abs(estimate.linear().col(2).dot(truth.linear().col(2))));
    m["plane_normal_error_deg"] = std::acos(cosine) * 180 / M_PI;
  }
  // Each controller's runs are judged around the force it presses with.
  const ForceBand band =
      context.scenario ? penForceBand(context.scenario->controller) : context.pen_force_band;
  m["pen_force_band_n"] = {band.min, band.max};
  m["pen_force_band_set_by_controller"] = band.set_by_controller;
  m["pen_force_in_band_fraction"] = forceInBandFraction(result.log, band, context.have_truth);
  double max_force = 0, max_torque = 0, max_effort = 0;
  for (const SessionTick& tick : result.log) {
    max_force = std::max(max_force, context.have_truth ? tick.true_force : tick.normal_force);
    max_torque = std::max(max_torque, tick.commanded_torque.cwiseAbs().maxCoeff());
    max_effort = std::max(max_effort, tick.effort.cwiseAbs().maxCoeff());
  }
  m["max_pen_force_n"] = max_force;
  m["max_joint_torque_nm"] = max_torque;
  m["max_measured_effort_nm"] = max_effort;
  m["sheet_residual_px"] = result.sheet.residual_px;
  m["drawing_time_s"] = result.drawing_time_s;
  m["sim_time_s"] = result.session_time_s;
  m["wall_time_s"] = context.wall_time_s;
  m["real_time_factor"] = context.wall_time_s > 0 ? result.session_time_s / context.wall_time_s : 0.0;
  nlohmann::json versions;
  for (const auto& [library, version] : context.versions) versions[library] = version;
  m["versions"] = versions;
  return m;
}

}  // namespace baxter
