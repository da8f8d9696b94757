#include "report/drawing_metrics.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "report/drawing_score.h"
#include "report/metric_table.h"

namespace baxter {

namespace {

double finiteOrNan(double v) { return std::isfinite(v) ? v : std::nan(""); }

// Visits each pen-down tick from its stroke's first touch (the first tick
// that `touches`) to the stroke's end, and says whether it is that first
// touch. The pen coming down onto the paper is not yet drawing: the pen
// figures start where it arrives.
template <class Touches, class Visit>
void forEachTickAfterFirstTouch(const std::vector<SessionTick>& log, Touches touches, Visit visit) {
  int stroke = -2;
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
    if (!touched && !touches(tick)) continue;
    const bool first_touch = !touched;
    touched = true;
    visit(tick, first_touch);
  }
}

double penForce(const SessionTick& tick, bool truth) { return truth ? tick.true_force : tick.normal_force; }

// The fraction of each stroke's time, from its first contact to its end,
// with the pen force (the truth's or the estimate's) inside the band.
double forceInBandFraction(const std::vector<SessionTick>& log, const ForceBand& band, bool truth) {
  int inside = 0, counted = 0;
  forEachTickAfterFirstTouch(
      log, [&](const SessionTick& tick) { return penForce(tick, truth) > 0.0; },
      [&](const SessionTick& tick, bool) {
        ++counted;
        if (band.contains(penForce(tick, truth))) ++inside;
      });
  return counted ? static_cast<double>(inside) / counted : 0.0;
}

// N: the controller's force estimate against the true force over the same
// ticks as the truth's force in band (from each stroke's first true contact
// to its end); NaN when the pen never touched.
struct ForceEstimateError {
  double rms = std::nan("");
  double peak = std::nan("");  // largest |estimate - truth|
};

ForceEstimateError forceEstimateError(const std::vector<SessionTick>& log) {
  double sum = 0.0, peak = 0.0;
  int counted = 0;
  forEachTickAfterFirstTouch(
      log, [](const SessionTick& tick) { return tick.true_force > 0.0; },
      [&](const SessionTick& tick, bool) {
        const double error = tick.normal_force - tick.true_force;
        sum += error * error;
        peak = std::max(peak, std::abs(error));
        ++counted;
      });
  ForceEstimateError result;
  if (counted) {
    result.rms = std::sqrt(sum / counted);
    result.peak = peak;
  }
  return result;
}

// s: the control period of the log, the median time between its ticks (0
// for fewer than two ticks or no time).
double tickPeriod(const std::vector<SessionTick>& log) {
  std::vector<double> steps;
  for (size_t i = 1; i < log.size(); ++i) {
    const double step = log[i].time - log[i - 1].time;
    if (step > 0.0) steps.push_back(step);
  }
  if (steps.empty()) return 0.0;
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  return steps[steps.size() / 2];
}

// How the pen stayed on the paper after each stroke's first touch.
struct PenContact {
  int pen_down_ticks = 0;   // after each stroke's first touch
  int off_paper_ticks = 0;  // of those, without contact
  int lift_offs = 0;        // contact -> no contact within a stroke
};

PenContact penContact(const std::vector<SessionTick>& log) {
  PenContact c;
  bool was_in_contact = false;
  forEachTickAfterFirstTouch(
      log, [](const SessionTick& tick) { return tick.contact; },
      [&](const SessionTick& tick, bool first_touch) {
        ++c.pen_down_ticks;
        if (!tick.contact) ++c.off_paper_ticks;
        if (!first_touch && was_in_contact && !tick.contact) ++c.lift_offs;
        was_in_contact = tick.contact;
      });
  return c;
}

// The most consecutive ticks of the log with the pen force above limit.
int longestRunAbove(const std::vector<SessionTick>& log, double limit, bool truth) {
  int longest = 0, run = 0;
  for (const SessionTick& tick : log) {
    run = penForce(tick, truth) > limit ? run + 1 : 0;
    longest = std::max(longest, run);
  }
  return longest;
}

// One comparison's figures against the input's own drawing, under prefix.
void addInputComparison(nlohmann::json& m, const std::string& prefix, const DrawingComparison& c) {
  m[prefix + "match"] = finiteOrNan(c.match);
  m[prefix + "chamfer_mm"] = finiteOrNan(c.chamfer_mm);
  m[prefix + "p95_distance_mm"] = finiteOrNan(c.p95_distance_mm);
  m[prefix + "coverage"] = c.coverage;
  m[prefix + "spurious_ink"] = c.spurious_ink;
  m[prefix + "missing_length_mm"] = c.missing_length_mm;
  m[prefix + "extra_length_mm"] = c.extra_length_mm;
}

// The break figures of one view, under prefix ("" the camera's, "truth_").
void addBreaks(nlohmann::json& m, const std::string& prefix, const StrokeBreakSummary& b) {
  m[prefix + "stroke_coverage"] = b.length_mm > 0 ? std::clamp(1.0 - b.missing_fraction, 0.0, 1.0) : 0.0;
  m[prefix + "breaks"] = b.breaks;
  m[prefix + "break_length_mm"] = b.missing_mm;
  m[prefix + "break_fraction"] = b.missing_fraction;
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
                       {"break_length_mm", f.missing_mm},
                       {"longest_break_mm", f.longest_break_mm},
                       {"landing_missing_mm", f.landing_missing_mm},
                       {"corner_distance_mm", f.corner_distance_mm},
                       {"start_overshoot_mm", f.start_overshoot_mm},
                       {"end_overshoot_mm", f.end_overshoot_mm}});
  }
  m[prefix + "per_stroke"] = strokes;
}

}  // namespace

// The completion's passes (SessionConfig::completion): what each looked at
// and drew again, the drawing before the first (camera and truth) and what
// the camera still finds missing.
void addCompletion(nlohmann::json& m, const SessionResult& result) {
  int passes = 0, strokes = 0;
  double length = 0.0, time = 0.0;
  nlohmann::json detail = nlohmann::json::array();
  for (const CompletionPass& pass : result.completion) {
    double missing = 0.0;
    for (const MissingStretch& stretch : pass.stretches) missing += stretch.missing_mm;
    if (pass.drawn) {
      ++passes;
      strokes += static_cast<int>(pass.stretches.size());
      length += pass.drawn_length_mm;
      time += pass.time_s;
    }
    nlohmann::json one = {{"coverage_before", finiteOrNan(pass.coverage_before)},
                          {"truth_coverage_before", finiteOrNan(pass.truth_coverage_before)},
                          {"stretches", pass.stretches.size()},
                          {"missing_mm", missing},
                          {"drawn", pass.drawn},
                          {"drawn_length_mm", pass.drawn_length_mm},
                          {"time_s", pass.time_s}};
    if (!pass.note.empty()) one["note"] = pass.note;
    detail.push_back(one);
  }
  m["completion_passes"] = passes;
  m["completion_strokes"] = strokes;
  m["completion_length_mm"] = length;
  m["completion_time_s"] = time;
  // Without a completion the drawing is its own first pass.
  if (result.completion.empty()) {
    m["first_pass_coverage"] = result.expected_vs_drawn.coverage;
    m["first_pass_extra_length_mm"] = result.expected_vs_drawn.extra_length_mm;
    if (!result.truth.ink.empty()) {
      m["first_pass_truth_coverage"] = result.expected_vs_truth.coverage;
      m["first_pass_truth_spurious_ink"] = result.expected_vs_truth.spurious_ink;
      m["first_pass_truth_extra_length_mm"] = result.expected_vs_truth.extra_length_mm;
    }
  } else {
    const CompletionPass& first = result.completion.front();
    m["first_pass_coverage"] = finiteOrNan(first.coverage_before);
    m["first_pass_extra_length_mm"] = finiteOrNan(first.extra_length_before_mm);
    if (!result.truth.ink.empty()) {
      m["first_pass_truth_coverage"] = finiteOrNan(first.truth_coverage_before);
      m["first_pass_truth_spurious_ink"] = finiteOrNan(first.truth_spurious_ink_before);
      m["first_pass_truth_extra_length_mm"] = finiteOrNan(first.truth_extra_length_before_mm);
    }
    m["completion_detail"] = detail;
    m["completion_paper_offset_mm"] = finiteOrNan(result.completion_paper_offset_mm);
  }
  double remaining = 0.0;
  for (const MissingStretch& stretch : result.completion_remaining) remaining += stretch.missing_mm;
  m["completion_remaining_stretches"] = result.completion_remaining.size();
  m["completion_remaining_mm"] = remaining;
}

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
  {
    // Where the drawing lies, by the camera: against the dots, which no
    // error of the camera's mount or of the arm's moves.
    const Eigen::Vector2d shift = drawingShift(result.expected, result.drawn, result.view) * 1000.0;
    m["drawing_shift_mm"] = {finiteOrNan(shift.x()), finiteOrNan(shift.y())};
    m["drawing_offset_mm"] = finiteOrNan(shift.norm());
  }
  m["coverage"] = drawn.coverage;
  m["spurious_ink"] = drawn.spurious_ink;
  m["planned_chamfer_mm"] = finiteOrNan(planned.chamfer_mm);
  m["planned_coverage"] = planned.coverage;
  m["interrupted"] = result.interrupted_by != 0;
  m["expected_length_mm"] = centreLineLengthMm(result.expected, result.view);
  if (!result.drawn.centre_line.empty()) m["ink_length_mm"] = centreLineLengthMm(result.drawn, result.view);
  m["missing_length_mm"] = drawn.missing_length_mm;
  m["extra_length_mm"] = drawn.extra_length_mm;
  const bool have_input = !result.input.ink.empty();
  const bool drawn_seen = !result.camera_after.image.empty() && !result.drawn.ink.empty();
  if (have_input) {
    addInputComparison(m, "input_planned_", result.input_vs_planned);
    if (drawn_seen) addInputComparison(m, "input_drawn_", result.input_vs_drawn);
  }
  if (drawn_seen) addBreaks(m, "", result.drawn_breaks);
  if (!result.final_picture_pose.empty()) m["final_picture_pose"] = result.final_picture_pose;
  if (!result.final_picture_note.empty()) m["final_picture_note"] = result.final_picture_note;
  if (!result.camera_after.image.empty()) {
    m["final_picture_resolution"] = {result.camera_after.image.cols, result.camera_after.image.rows};
    m["final_picture_mm_per_px"] =
        finiteOrNan(result.final_picture_mm_per_px > 0 ? result.final_picture_mm_per_px : std::nan(""));
  }
  if (context.have_truth && !result.truth.ink.empty()) {
    // The twin's true ink, at truth_px_per_mm: what the twin is judged by.
    const DrawingComparison& t = result.expected_vs_truth;
    m["truth_px_per_mm"] = result.truth_view.px_per_mm;
    m["truth_match_expected_drawn"] = finiteOrNan(t.match);
    m["truth_chamfer_mm"] = finiteOrNan(t.chamfer_mm);
    const Eigen::Vector2d shift =
        drawingShift(result.truth_expected, result.truth, result.truth_view) * 1000.0;
    m["truth_drawing_shift_mm"] = {finiteOrNan(shift.x()), finiteOrNan(shift.y())};
    m["truth_drawing_offset_mm"] = finiteOrNan(shift.norm());
    m["truth_p95_distance_mm"] = finiteOrNan(t.p95_distance_mm);
    m["truth_coverage"] = t.coverage;
    m["truth_spurious_ink"] = t.spurious_ink;
    m["truth_ink_length_mm"] = centreLineLengthMm(result.truth, result.truth_view);
    m["truth_missing_length_mm"] = t.missing_length_mm;
    m["truth_extra_length_mm"] = t.extra_length_mm;
    if (have_input) addInputComparison(m, "input_truth_", result.input_vs_truth);
    addBreaks(m, "truth_", result.truth_breaks);
  }
  if (!drawn_seen) {
    // No picture of the drawing (the session stopped before it, or its
    // dots were not seen): nothing drawn can be measured.
    for (const MetricInfo& metric : metricTable()) {
      if (metric.from_drawn_picture) m[metric.name] = nullptr;
    }
  }
  addCompletion(m, result);
  m["sheet_moves_seen"] = result.sheet_moves.size();
  if (result.sheet_track_pictures > 0) {
    m["sheet_track_pictures"] = result.sheet_track_pictures;
    m["sheet_track_misses"] = result.sheet_track_misses;
  }
  if (!result.sheet_moves.empty()) {
    const SheetMoveSeen& last = result.sheet_moves.back();
    m["sheet_move_seen_mm"] = {last.shift.x() * 1000, last.shift.y() * 1000};
    m["sheet_move_seen_deg"] = last.rotation * 180 / M_PI;
    m["sheet_move_seen_time_s"] = last.time;
  }
  m["sheet_estimate"] = result.sheet_method;
  m["touch_time_s"] = result.touch_time_s;
  if (result.touched) {
    nlohmann::json contacts = nlohmann::json::array();
    for (const Eigen::Vector3d& c : result.touch_contacts)
      contacts.push_back({c.x() * 1000, c.y() * 1000, c.z() * 1000});
    m["touch_contacts_mm"] = contacts;
    m["touch_forces_n"] = result.touch_forces;
    m["touch_points"] = result.touch_points;
  }
  if (context.have_truth) {
    const Eigen::Isometry3d& truth = context.true_rMo;
    auto judge = [&](const std::string& prefix, const Eigen::Isometry3d& estimate) {
      m[prefix + "plane_position_error_mm"] = (estimate.translation() - truth.translation()).norm() * 1000;
      const double into_paper = truth.linear().col(2).dot(estimate.translation() - truth.translation());
      m[prefix + "plane_height_error_mm"] = std::abs(into_paper) * 1000;
      m[prefix + "plane_height_offset_mm"] = into_paper * 1000;
      const double cosine = std::min(1.0, std::abs(estimate.linear().col(2).dot(truth.linear().col(2))));
      m[prefix + "plane_normal_error_deg"] = std::acos(cosine) * 180 / M_PI;
      // The estimate's x axis against the true one, both in the true plane.
      const Eigen::Vector3d x = truth.linear().transpose() * estimate.linear().col(0);
      m[prefix + "plane_yaw_error_deg"] = std::abs(std::atan2(x.y(), x.x())) * 180 / M_PI;
    };
    judge("", result.sheet.rMo);
    if (result.touched) judge("before_touch_", result.sheet_before_touch);
  }
  // Each controller's runs are judged around the force it presses with.
  const ForceBand band =
      context.scenario ? penForceBand(context.scenario->controller) : context.pen_force_band;
  m["pen_force_band_n"] = {band.min, band.max};
  m["pen_force_band_set_by_controller"] = band.set_by_controller;
  m["pen_force_in_band_fraction"] = forceInBandFraction(result.log, band, context.have_truth);
  m["pen_force_in_band_fraction_estimate"] = forceInBandFraction(result.log, band, false);
  if (context.have_truth) {
    m["pen_force_in_band_fraction_truth"] = forceInBandFraction(result.log, band, true);
    const ForceEstimateError estimate_error = forceEstimateError(result.log);
    m["pen_force_estimate_rms_error_n"] = finiteOrNan(estimate_error.rms);
    m["pen_force_estimate_peak_error_n"] = finiteOrNan(estimate_error.peak);
  }
  const double period = tickPeriod(result.log);
  const double force_limit =
      context.scenario ? context.scenario->controller.safety.pen_force_limit : context.pen_force_limit;
  m["longest_over_force_limit_s"] = longestRunAbove(result.log, force_limit, context.have_truth) * period;
  const PenContact contact = penContact(result.log);
  const double pen_down_s = contact.pen_down_ticks * period;
  m["pen_lift_offs"] = contact.lift_offs;
  m["pen_lift_offs_per_s"] = pen_down_s > 0 ? contact.lift_offs / pen_down_s : 0.0;
  m["pen_off_paper_fraction"] =
      contact.pen_down_ticks ? static_cast<double>(contact.off_paper_ticks) / contact.pen_down_ticks : 0.0;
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
  int search_places = 0;
  for (const SheetSearchPlace& place : result.sheet_search)
    search_places += place.reached && !place.move.isApprox(Eigen::Isometry3d::Identity());
  m["sheet_search_places"] = search_places;
  m["final_picture_search_place"] = result.final_picture_search_place;
  m["drawing_time_s"] = result.drawing_time_s;
  m["settle_wait_s"] = result.settle_wait_s;
  m["settle_timeouts"] = result.settle_timeouts;
  m["landing_wait_s"] = result.landing_wait_s;
  m["landing_timeouts"] = result.landing_timeouts;
  m["sim_time_s"] = result.session_time_s;
  m["controller_update_us"] = result.controller_update_us_mean;
  m["controller_update_max_us"] = result.controller_update_us_max;
  m["wall_time_s"] = context.wall_time_s;
  m["real_time_factor"] = context.wall_time_s > 0 ? result.session_time_s / context.wall_time_s : 0.0;
  m["score"] = drawingScore(m);
  nlohmann::json versions;
  for (const auto& [library, version] : context.versions) versions[library] = version;
  m["versions"] = versions;
  return m;
}

}  // namespace baxter
