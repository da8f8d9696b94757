#include "report/drawing_report.h"

#include <algorithm>

#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>

#include "io/child_process.h"
#include "io/interrupt.h"
#include "io/text_file.h"
#include "report/metric_table.h"

namespace baxter {

namespace fs = std::filesystem;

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

std::vector<std::string> boundViolations(const nlohmann::json& metrics, const Scenario& scenario) {
  std::vector<std::string> violations;
  for (const MetricBound& bound : scenario.bounds) {
    // Only a simulation knows the true sheet: on the robot these bounds do
    // not apply.
    const MetricInfo* info = findMetric(bound.metric);
    const bool needs_truth = info && info->needs_truth;
    if (needs_truth && !metrics.contains(bound.metric)) continue;
    if (!metrics.contains(bound.metric) || !metrics[bound.metric].is_number()) {
      violations.push_back(bound.metric + " is not available");
      continue;
    }
    const double value = metrics[bound.metric].get<double>();
    std::ostringstream text;
    // Written so that NaN fails: a value that cannot be judged misses its bound.
    if (!std::isfinite(value))
      text << bound.metric << " could not be measured (" << value << ")";
    else if (!(value >= bound.min))
      text << bound.metric << " = " << value << " is below its bound " << bound.min;
    else if (!(value <= bound.max))
      text << bound.metric << " = " << value << " is above its bound " << bound.max;
    if (!text.str().empty()) violations.push_back(text.str());
  }
  // A drawing whose picture exists but cannot be judged is no pass either.
  for (const MetricInfo& metric : metricTable()) {
    if (!metric.must_be_measurable) continue;
    const char* key = metric.name;
    if (metrics.contains(key) && metrics[key].is_number() && !std::isfinite(metrics[key].get<double>()))
      violations.push_back(std::string(key) + " could not be measured from the final picture");
  }
  return violations;
}

std::string htmlEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else if (c == '\'')
      out += "&#39;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

namespace {

void writePicture(const fs::path& path, const cv::Mat& image) {
  if (image.empty()) return;
  if (!cv::imwrite(path.string(), image))
    throw std::runtime_error(path.string() + ": cannot write the picture");
}

// A drawing picture as people look at it: dark strokes on white.
cv::Mat onPaper(const cv::Mat& ink) {
  cv::Mat picture;
  cv::bitwise_not(ink, picture);
  return picture;
}

// Writes every stride-th tick of the log as CSV.
void writeLog(const fs::path& path, const std::vector<SessionTick>& log, const Eigen::Isometry3d& rMo,
              size_t stride = 1) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path.string() + ": cannot write the log");
  out << "time_s";
  for (const char* group : {"q", "q_des", "dq", "effort", "torque"}) {
    for (int i = 0; i < kArmJoints; ++i) out << "," << group << i;
  }
  out << ",pen_x,pen_y,pen_z,ref_x,ref_y,ref_z,pen_height_m,force_x,force_y,force_z,normal_force_n,true_"
         "force_n,"
         "height_offset_m,contact,drawing,stroke\n";
  const Eigen::Isometry3d oMr = rMo.inverse();
  char buffer[64];
  auto put = [&](double v) {
    std::snprintf(buffer, sizeof buffer, ",%.6g", v);
    out << buffer;
  };
  for (size_t row = 0; row < log.size(); row += stride) {
    const SessionTick& t = log[row];
    std::snprintf(buffer, sizeof buffer, "%.4f", t.time);
    out << buffer;
    for (const JointVector* v : {&t.q, &t.q_desired, &t.dq, &t.effort, &t.commanded_torque}) {
      for (int i = 0; i < kArmJoints; ++i) put((*v)[i]);
    }
    for (int i = 0; i < 3; ++i) put(t.pen_position[i]);
    for (int i = 0; i < 3; ++i) put(t.pen_reference[i]);
    put(-(oMr * t.pen_position).z());  // above the believed paper surface
    for (int i = 0; i < 3; ++i) put(t.force_in_sheet[i]);
    put(t.normal_force);
    put(t.true_force);
    put(t.height_offset);
    out << "," << (t.contact ? 1 : 0) << "," << (t.drawing ? 1 : 0) << "," << t.stroke << "\n";
  }
}

// The gnuplot script of the four plots of the thesis's figures 22, 23, 24, 34.
std::string plotScript(double band_low, double band_high) {
  std::ostringstream g;
  g << "# Plots of a drawing's log (plot_data.csv: every few ticks of log.csv); run `gnuplot plots.gp`\n"
       "# in this folder to redraw them.\n"
       "set datafile separator ','\nset key autotitle columnhead\nset grid\n"
       "set terminal pngcairo size 1400,1000 font 'sans,10'\n"
       "set output 'plot_joints.png'\nset multiplot layout 4,2 title 'Desired (dashed) and measured joint "
       "positions'\n"
       "names = 's0 s1 e0 e1 w0 w1 w2'\n"
       "do for [i=0:6] {\n  set title word(names, i+1)\n  set xlabel 'time (s)'\n  set ylabel 'rad'\n"
       "  plot 'plot_data.csv' using 1:(column(2+i)) with lines lw 1.5 title 'measured', "
       "'' using 1:(column(9+i)) with lines dt 2 lw 1.5 title 'desired'\n}\nunset multiplot\n"
       "set terminal pngcairo size 1200,500 font 'sans,10'\n"
       "set output 'plot_forces.png'\nset title 'End-point force in the sheet frame'\nset xlabel 'time (s)'\n"
       "set ylabel 'N'\n";
  g << "set object 1 rect from graph 0, first " << band_low << " to graph 1, first " << band_high
    << " fc rgb '#d8f0d8' fs solid 0.5 behind\n";
  g << "plot 'plot_data.csv' using 1:'force_x' with lines title 'x', '' using 1:'force_y' with lines title "
       "'y', "
       "'' using 1:'normal_force_n' with lines lw 2 title 'pressing (estimated)', "
       "'' using 1:'true_force_n' with lines lw 1 dt 3 title 'pressing (true, twin only)'\n"
       "unset object 1\n"
       "set output 'plot_height.png'\nset title 'Pen height above the estimated sheet and the force-adaptive "
       "offset'\n"
       "set ylabel 'm'\nplot 'plot_data.csv' using 1:'pen_height_m' with lines title 'pen tip height', "
       "'' using 1:'height_offset_m' with lines title 'height offset'\n"
       "set output 'plot_torques.png'\nset title 'Commanded joint torques'\nset ylabel 'N m'\n"
       "plot for [i=0:6] 'plot_data.csv' using 1:(column(30+i)) with lines title word(names, i+1)\n";
  return g.str();
}

std::string reportHtml(const nlohmann::json& metrics, const RunContext& context,
                       const std::string& plots_missing) {
  std::ostringstream h;
  const std::string name = context.scenario ? context.scenario->name : "drawing";
  h << "<!DOCTYPE html>\n<html><head><meta charset='utf-8'><title>" << htmlEscape(name) << "</title>\n"
    << "<style>body{font-family:sans-serif;margin:2em;max-width:1400px}img{max-width:100%;border:1px solid "
       "#ccc}"
       "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:3px 8px;text-align:left}"
       ".grid{display:grid;grid-template-columns:repeat(3,1fr);gap:1em}figure{margin:0}</style></"
       "head><body>\n";
  h << "<h1>" << htmlEscape(name) << "</h1>\n";
  if (context.scenario && !context.scenario->description.empty()) {
    h << "<p>" << htmlEscape(context.scenario->description) << "</p>\n";
  }
  if (!metrics.value("completed", true)) {
    h << "<p><b>Stopped early:</b> " << htmlEscape(metrics.value("stop_reason", std::string())) << "</p>\n";
  }
  h << "<div class='grid'>\n";
  for (const auto& [file, caption] :
       std::vector<std::pair<std::string, std::string>>{{"expected.png", "Expected"},
                                                        {"planned.png", "Planned (measured pen tip)"},
                                                        {"drawn.png", "Drawn (camera)"},
                                                        {"camera_before.png", "Camera before"},
                                                        {"camera_after.png", "Camera after"}}) {
    h << "<figure><img src='" << file << "'><figcaption>" << caption << "</figcaption></figure>\n";
  }
  h << "</div>\n<h2>Metrics</h2>\n<table>\n";
  for (const auto& [key, value] : metrics.items()) {
    if (key == "versions") continue;
    const MetricInfo* info = findMetric(key);
    std::string note = info ? metricNote(*info) : "";
    if (info) note = std::string(info->meaning) + (note.empty() ? "" : " (" + note + ")");
    h << "<tr><th>" << htmlEscape(key) << "</th><td>" << htmlEscape(value.dump()) << "</td><td>"
      << htmlEscape(note) << "</td></tr>\n";
  }
  h << "</table>\n";
  if (plots_missing.empty()) {
    h << "<h2>Plots</h2>\n";
    for (const char* plot : {"plot_joints.png", "plot_forces.png", "plot_height.png", "plot_torques.png"}) {
      h << "<p><img src='" << plot << "'></p>\n";
    }
  } else {
    h << "<p>No plots: " << htmlEscape(plots_missing) << ".</p>\n";
  }
  h << "<h2>Versions</h2><p>";
  for (const auto& [library, version] : metrics["versions"].items()) {
    h << htmlEscape(library) << " " << htmlEscape(version.get<std::string>()) << "; ";
  }
  h << "</p>\n<p>Files: <a href='metrics.json'>metrics.json</a>, <a href='log.csv'>log.csv</a>, "
       "<a href='scenario.yaml'>scenario.yaml</a>, <a "
       "href='strokes.svg'>strokes.svg</a></p>\n</body></html>\n";
  return h.str();
}

}  // namespace

void writeRunOutputs(const std::string& folder, const SessionResult& result, nlohmann::json metrics,
                     const RunContext& context) {
  const fs::path partial(folder);
  writePicture(partial / "expected.png", onPaper(result.expected.ink));
  writePicture(partial / "planned.png", onPaper(result.planned.ink));
  writePicture(partial / "drawn.png", onPaper(result.drawn.ink));
  writePicture(partial / "drawn_front_view.png", result.drawn_front_view);
  writePicture(partial / "camera_before.png", result.camera_before.image);
  writePicture(partial / "camera_after.png", result.camera_after.image);
  if (!context.strokes_svg.empty())
    writeTextFileAtomically((partial / "strokes.svg").string(), context.strokes_svg);
  writeTextFileAtomically((partial / "scenario.yaml").string(), context.effective_scenario);
  writeLog(partial / "log.csv", result.log, result.sheet.rMo);
  // The plots need no more points than they have pixels across.
  writeLog(partial / "plot_data.csv", result.log, result.sheet.rMo,
           std::max<size_t>(1, result.log.size() / 1500));
  const double low = metrics["pen_force_band_n"][0].get<double>(),
               high = metrics["pen_force_band_n"][1].get<double>();
  writeTextFileAtomically((partial / "plots.gp").string(), plotScript(low, high));
  std::string plots_missing;
  if (interruptRequested()) {
    plots_missing = "the run was interrupted";
  } else {
    // An argument vector, never a shell: the folder's name is only data.
    ChildSpec gnuplot;
    gnuplot.argv = {"gnuplot", "plots.gp"};
    gnuplot.working_dir = partial.string();
    gnuplot.stdout_path = (partial / "gnuplot.log").string();
    gnuplot.stderr_path = "=stdout";
    const ChildExit plotted = runChild(gnuplot);
    if (!plotted.started)
      plots_missing = "gnuplot was not found (Debian package gnuplot-nox)";
    else if (!plotted.succeeded())
      plots_missing = "gnuplot failed (" + plotted.describe() + ", see gnuplot.log)";
  }
  if (interruptRequested()) {  // while plotting, say
    metrics["interrupted"] = true;
    metrics["interrupt_signal"] = interruptSignal();
  }
  writeTextFileAtomically((partial / "metrics.json").string(), metrics.dump(2) + "\n");
  writeTextFileAtomically((partial / "report.html").string(), reportHtml(metrics, context, plots_missing));
  std::error_code error;
  for (const auto& [name, source] : context.extra_files) {
    fs::rename(source, partial / name, error);
    if (error) {  // another file system: copy, then remove
      error.clear();
      fs::copy_file(source, partial / name, fs::copy_options::overwrite_existing, error);
      if (error)
        throw std::runtime_error(source + ": cannot move it into " + folder + " (" + error.message() + ")");
      fs::remove(source, error);
    }
  }
}

}  // namespace baxter
