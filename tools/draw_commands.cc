#include "draw_commands.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "backends.h"
#include "io/interrupt.h"
#include "io/result_folder.h"
#include "io/text_file.h"
#include "planning/shapes.h"
#include "planning/stroke_files.h"
#include "planning/stroke_plan.h"

namespace baxter {

namespace {

std::string millimetres(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", metres * 1000.0);
  return text;
}

StrokePlanConfig planConfig(const StrokesOptions& o) {
  StrokePlanConfig config;
  // The planner checks the ranges; a NaN or infinity is a typing error here.
  const std::pair<const char*, double> numbers[] = {
      {"--mm-per-px", o.mm_per_px}, {"--speed", o.speed_mm_s}, {"--acceleration", o.acceleration_mm_s2},
      {"--hover", o.hover_mm},      {"--corner", o.corner_mm}, {"--tolerance", o.tolerance_mm},
      {"--spur-px", o.spur_px}};
  for (const auto& [option, value] : numbers) {
    if (!std::isfinite(value) || std::abs(value) > 1e9) {
      char text[32];
      std::snprintf(text, sizeof text, "%g", value);
      throw std::runtime_error(std::string(option) + " " + text + ": not a finite number of a sane size");
    }
  }
  config.metres_per_pixel = o.mm_per_px / 1000.0;
  if (!o.size.empty()) {
    double width = 0, height = 0;
    char extra = 0;
    const int read = std::sscanf(o.size.c_str(), "%lfx%lf%c", &width, &height, &extra);
    if (!(read == 1 || read == 2) || !(width > 0) || !std::isfinite(width) ||
        (read == 2 && (!(height > 0) || !std::isfinite(height)))) {
      throw std::runtime_error("--size " + o.size + ": give W or WxH in millimetres, e.g. --size 200x150");
    }
    config.fit_size = Eigen::Vector2d(width, read == 2 ? height : 0.0) / 1000.0;
  }
  double x = 0, y = 0;
  char extra = 0;
  if (std::sscanf(o.centre.c_str(), "%lf,%lf%c", &x, &y, &extra) != 2 || !std::isfinite(x) ||
      !std::isfinite(y)) {
    throw std::runtime_error("--center " + o.centre + ": give X,Y in millimetres, e.g. --center 0,-20");
  }
  config.centre = Eigen::Vector2d(x, y) / 1000.0;
  config.extraction.threshold = o.threshold;
  config.extraction.tracing =
      o.tracing == "thesis" ? StrokeTracing::kThesisContours : StrokeTracing::kSkeletonGraph;
  config.extraction.spur_length_px = o.spur_px;
  config.ordering = o.order == "optimise" ? StrokeOrdering::kShortestTravel
                    : o.order == "keep"   ? StrokeOrdering::kAsGiven
                                          : StrokeOrdering::kAutomatic;
  config.svg_tolerance = o.tolerance_mm / 1000.0;
  config.timing.method =
      o.timing == "thesis" ? TimingMethod::kThesisConstantSpeed : TimingMethod::kSpeedProfile;
  config.timing.max_drawing_speed = o.speed_mm_s / 1000.0;
  config.timing.max_acceleration = o.acceleration_mm_s2 / 1000.0;
  config.timing.hover_height = o.hover_mm / 1000.0;
  config.timing.landing_height = std::min(config.timing.landing_height, config.timing.hover_height);
  config.timing.corner_deviation = o.corner_mm / 1000.0;
  config.allow_long_plans = o.allow_long;
  return config;
}

int runStrokes(const StrokesOptions& options) {
  const StrokePlanConfig config = planConfig(options);
  checkResultTarget(options.out_dir);  // before any work
  const StrokePlan plan = planStrokes(options.input, config);
  ResultFolder folder(options.out_dir);
  writeTextFileAtomically(folder.path() + "/strokes.json", strokesJson(plan.strokes));
  writeTextFileAtomically(folder.path() + "/strokes.svg", strokesSvg(plan.strokes, config.sheet));
  writeImageAtomically(folder.path() + "/preview.png", renderPreview(plan.trajectory, config.sheet));
  folder.finish();
  const std::string json_path = folder.target() + "/strokes.json";
  const std::string svg_path = folder.target() + "/strokes.svg";
  const std::string preview_path = folder.target() + "/preview.png";
  for (const std::string& note : plan.notes) std::cout << "note: " << note << "\n";
  std::cout << options.input << ": " << plan.strokes.size() << " strokes, pen down "
            << millimetres(plan.figures.pen_down_length) << " mm, pen up "
            << millimetres(plan.figures.pen_up_length) << " mm (travel between strokes "
            << millimetres(plan.pen_up_travel) << " mm";
  if (plan.reordered)
    std::cout << ", " << millimetres(plan.pen_up_travel_as_given) << " mm in the input's order";
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%.1f", plan.figures.duration);
  std::cout << "), drawing time " << seconds << " s\n"
            << "wrote " << json_path << ", " << svg_path << ", " << preview_path << "\n";
  return 0;
}

int runCommand(const DrawCommand& c) {
  if (c.name == "camera") {
    renderScenePictures(c.camera_out, c.camera_pose);
    return 0;
  }
  if (c.name == "run") {
    const RunOutcome outcome = runScenario(c.run);
    std::cout << outcomeLine(outcome) << "\n";
    const nlohmann::json& m = outcome.metrics;
    if (!m.value("completed", false)) {
      std::cerr << "baxter-draw: " << m.value("stop_reason", std::string("stopped early"))
                << " (what was done is in " << outcome.out_dir << ")\n";
    }
    for (const std::string& v : outcome.violations) std::cerr << "baxter-draw: bound missed: " << v << "\n";
    return outcome.exitStatus();
  }
  if (c.name == "calibrate") {
    const RunOutcome outcome = calibrateScenario(c.calibrate);
    const nlohmann::json& m = outcome.metrics;
    if (!m.value("calibrated", false)) {
      std::cerr << "baxter-draw: the rig was not calibrated: " << m.value("failure", std::string("unknown"))
                << " (what was seen is in " << outcome.out_dir << ")\n";
      return 1;
    }
    auto number = [&](const char* key) { return m.value(key, 0.0); };
    const auto& pen = m["calibration_pen_tip_offset_mm"];
    char line[400];
    std::snprintf(
        line, sizeof line,
        "%s/calibration.yaml: the hand camera %.1f mm and %.2f deg from the model's mount (%d views, the "
        "sheet within %.2f mm and %.2f deg over them), the pen tip %.2f/%.2f mm across the pen (%d marks, "
        "within %.2f mm); %.1f s robot time in %.1f s",
        outcome.out_dir.c_str(), number("calibration_camera_change_mm"),
        number("calibration_camera_change_deg"), m.value("calibration_views", 0),
        number("calibration_sheet_spread_mm"), number("calibration_sheet_spread_deg"),
        pen.at(0).get<double>(), pen.at(1).get<double>(), m.value("calibration_marks", 0),
        number("calibration_marks_residual_mm"), number("robot_time_s"), number("wall_time_s"));
    std::cout << line << "\n";
    if (m.contains("calibration_camera_error_mm"))
      std::printf(
          "  the twin's truth: the mount %.2f mm and %.2f deg off (before: %.2f mm, %.2f deg), the pen tip "
          "%.2f mm across the pen (before: %.2f mm)\n",
          number("calibration_camera_error_mm"), number("calibration_camera_error_deg"),
          number("calibration_camera_error_before_mm"), number("calibration_camera_error_before_deg"),
          number("calibration_pen_tip_error_across_mm"), number("calibration_pen_tip_error_before_mm"));
    return 0;
  }
  if (c.name == "report") {
    const RunOutcome outcome = reportFromBag(c.report_bag, c.report_out, c.report_truth);
    std::cout << outcomeLine(outcome)
              << (outcome.metrics.value("completed", false) ? "" : " (the drawing stopped early)") << "\n";
    for (const std::string& v : outcome.violations) std::cerr << "baxter-draw: bound missed: " << v << "\n";
    return outcome.metrics.value("completed", false) ? (outcome.violations.empty() ? 0 : 2) : 1;
  }
  if (c.name == "compare") {
    const std::string self = std::filesystem::canonical("/proc/self/exe").string();
    return compareScenarios(c.compare_scenarios, c.compare_runs, c.compare_jobs, c.compare_out, self);
  }
  if (c.name == "sweep") {
    const std::string self = std::filesystem::canonical("/proc/self/exe").string();
    return runSweep(c.sweep, self);
  }
  if (c.name == "sweep-task") return runSweepTask(c.task_dir, c.task_index);
  if (c.name == "sweep-status") return sweepStatus(c.status_dir);
  if (c.name == "sweep-collect") return sweepCollect(c.collect_dir, c.collect_keep, c.collect_budget);
  if (c.name == "strokes") return runStrokes(c.strokes);
  if (c.name == "play") {
    const PlayOutcome outcome = playGame(c.play);
    std::cout << c.play.out_dir << "/report.html: " << outcome.game["winner"].get<std::string>() << " after "
              << outcome.game["moves"].size() << " moves, board coverage "
              << outcome.metrics["board"].value("coverage", 0.0) << ", "
              << outcome.game.value("robot_time_s", 0.0) << " s robot time in " << outcome.wall_time_s
              << " s\n";
    return 0;
  }
  throw std::runtime_error("no such command: " + c.name);
}

}  // namespace

}  // namespace baxter

int baxterDrawCommand(const baxter::DrawCommand& command) {
  baxter::installInterruptHandlers();
  try {
    return baxter::runCommand(command);
  } catch (const std::exception& e) {
    std::cerr << "baxter-draw: " << e.what() << "\n";
    if (baxter::interruptRequested()) return baxter::interruptExitStatus(baxter::interruptSignal());
    return 1;
  }
}
