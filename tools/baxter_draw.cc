// baxter-draw: the program people run. `camera` renders the scene (the
// left hand camera's picture of the sheet and an overview of the robot at
// the table); `strokes` plans a drawing: strokes from an image, an SVG or a
// built-in shape, ordered and timed, with pictures to check them by; `run`
// and `compare` draw scenarios, `sweep` many seeded, perturbed variants of
// them (locally or as a Slurm job array); `play` plays tic-tac-toe against the robot.
#include <CLI/CLI.hpp>
#include <thread>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include "backends.h"
#include "draw_play.h"
#include "draw_run.h"
#include "draw_sweep.h"
#include "io/interrupt.h"
#include "io/result_folder.h"
#include "session/drawing_run.h"

#include "io/text_file.h"
#include "planning/shapes.h"
#include "planning/stroke_files.h"
#include "planning/stroke_plan.h"

namespace {

// The strokes command's options as typed, millimetres and mm/s.
struct StrokesOptions {
  std::string input;
  std::string out_dir = "out/strokes";
  double mm_per_px = 0.0;
  std::string size;
  std::string centre = "0,0";
  int threshold = 70;
  std::string tracing = "graph";
  std::string order = "auto";
  std::string timing = "smooth";
  double speed_mm_s = 50.0;
  double acceleration_mm_s2 = 500.0;
  double hover_mm = 50.0;
  double corner_mm = 0.25;
  double tolerance_mm = 0.05;
  double spur_px = 0.0;
  bool allow_long = false;  // more strokes or a longer drawing than the planner's bounds
};

std::string millimetres(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", metres * 1000.0);
  return text;
}

baxter::StrokePlanConfig planConfig(const StrokesOptions& o) {
  baxter::StrokePlanConfig config;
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
      o.tracing == "thesis" ? baxter::StrokeTracing::kThesisContours : baxter::StrokeTracing::kSkeletonGraph;
  config.extraction.spur_length_px = o.spur_px;
  config.ordering = o.order == "optimise" ? baxter::StrokeOrdering::kShortestTravel
                    : o.order == "keep"   ? baxter::StrokeOrdering::kAsGiven
                                          : baxter::StrokeOrdering::kAutomatic;
  config.svg_tolerance = o.tolerance_mm / 1000.0;
  config.timing.method =
      o.timing == "thesis" ? baxter::TimingMethod::kThesisConstantSpeed : baxter::TimingMethod::kSpeedProfile;
  config.timing.max_drawing_speed = o.speed_mm_s / 1000.0;
  config.timing.max_acceleration = o.acceleration_mm_s2 / 1000.0;
  config.timing.hover_height = o.hover_mm / 1000.0;
  config.timing.landing_height = std::min(config.timing.landing_height, config.timing.hover_height);
  config.timing.corner_deviation = o.corner_mm / 1000.0;
  config.allow_long_plans = o.allow_long;
  return config;
}

int runStrokes(const StrokesOptions& options) {
  const baxter::StrokePlanConfig config = planConfig(options);
  baxter::checkResultTarget(options.out_dir);  // before any work
  const baxter::StrokePlan plan = baxter::planStrokes(options.input, config);
  baxter::ResultFolder folder(options.out_dir);
  baxter::writeTextFileAtomically(folder.path() + "/strokes.json", baxter::strokesJson(plan.strokes));
  baxter::writeTextFileAtomically(folder.path() + "/strokes.svg",
                                  baxter::strokesSvg(plan.strokes, config.sheet));
  baxter::writeImageAtomically(folder.path() + "/preview.png",
                               baxter::renderPreview(plan.trajectory, config.sheet));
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

}  // namespace

int main(int argc, char** argv) {
  // First of all, so that a stop asked for at any time is seen.
  baxter::installInterruptHandlers();
  CLI::App app{"baxter-draw: Baxter drawing with a pen, in the twin or on the robot"};
  app.require_subcommand(1);
  CLI::App* camera = app.add_subcommand("camera", "Render the left hand camera's picture of the scene");
  std::string out_dir = "out/camera";
  std::string pose = "drawing_ready";
  camera->add_option("--out", out_dir, "output folder")->capture_default_str();
  camera->add_option("--pose", pose, "named pose of models/poses.yaml")->capture_default_str();

  // CLI::Range lets NaN through (no comparison with it is true), and a NaN
  // centre went on into the plan: every number is checked finite when read.
  const CLI::Validator finite(
      [](std::string& text) {
        double value = 0;
        return CLI::detail::lexical_cast(text, value) && std::isfinite(value)
                   ? std::string()
                   : "'" + text + "' is not a finite number";
      },
      "FINITE");
  const CLI::Validator finite_pair(
      [&finite](std::string& text) {
        const size_t comma = text.find(',');
        std::string x = text.substr(0, comma), y = comma == std::string::npos ? "" : text.substr(comma + 1);
        if (comma == std::string::npos || !finite(x).empty() || !finite(y).empty())
          return "'" + text + "' is not X,Y in finite numbers";
        return std::string();
      },
      "X,Y");
  StrokesOptions so;
  CLI::App* strokes = app.add_subcommand(
      "strokes",
      "Plan a drawing: strokes from an image, an SVG or a built-in shape, ordered and timed; writes\n"
      "strokes.json and strokes.svg (sheet millimetres, drawing order) and preview.png (pen down blue,\n"
      "pen up orange, stroke starts green). Sheet frame: origin at the drawing zone's centre, x right,\n"
      "y down as read from the robot's side.");
  strokes
      ->add_option("INPUT", so.input,
                   "an image file, an .svg file, or a built-in shape: " + baxter::shapeSpecHelp())
      ->required();
  auto* scale =
      strokes
          ->add_option("--mm-per-px", so.mm_per_px,
                       "scale of an image (the thesis's r, image centre at --center); for an SVG, mm per "
                       "CSS pixel")
          ->check(finite);
  auto* size = strokes->add_option("--size", so.size,
                                   "W or WxH in mm: fit the drawing into this width (and height), centred at "
                                   "--center; default: images 300x200, SVGs their own size");
  scale->excludes(size);
  size->excludes(scale);
  strokes->add_option("--center", so.centre, "X,Y in mm on the sheet")
      ->check(finite_pair)
      ->capture_default_str();
  strokes->add_option("--out", so.out_dir, "output folder")->capture_default_str();
  strokes->add_option("--threshold", so.threshold, "images: grey level at or below which a pixel is line")
      ->capture_default_str();
  strokes
      ->add_option("--tracing", so.tracing,
                   "images: graph (every line once, joined at junctions) or thesis (two-step contours)")
      ->check(CLI::IsMember({"graph", "thesis"}))
      ->capture_default_str();
  strokes
      ->add_option("--spur-px", so.spur_px,
                   "images: drop free branches shorter than this (0: twice the line width)")
      ->check(finite)
      ->capture_default_str();
  strokes
      ->add_option(
          "--order", so.order,
          "auto (shortest travel for images and SVGs, the thesis's order for shapes), optimise or keep")
      ->check(CLI::IsMember({"auto", "optimise", "keep"}))
      ->capture_default_str();
  strokes
      ->add_option(
          "--timing", so.timing,
          "smooth (bounded acceleration, slower in corners) or thesis (one point per tick at full speed)")
      ->check(CLI::IsMember({"smooth", "thesis"}))
      ->capture_default_str();
  strokes->add_option("--speed", so.speed_mm_s, "mm/s, the largest drawing speed")
      ->check(finite)
      ->capture_default_str();
  strokes->add_option("--acceleration", so.acceleration_mm_s2, "mm/s^2, along the path and across corners")
      ->check(finite)
      ->capture_default_str();
  strokes->add_option("--hover", so.hover_mm, "mm above the paper between strokes")
      ->check(finite)
      ->capture_default_str();
  strokes->add_option("--corner", so.corner_mm, "mm, how far a rounded corner may cut inside")
      ->check(finite)
      ->capture_default_str();
  strokes->add_option("--tolerance", so.tolerance_mm, "mm, SVG curves flattened within this")
      ->check(finite)
      ->capture_default_str();
  strokes->add_flag("--allow-long", so.allow_long,
                    "plan more than 5000 strokes or a drawing of over an hour");

  baxter::RunOptions ro;
  int seed = 0;
  CLI::App* run = app.add_subcommand(
      "run",
      "Draw a scenario (the thesis's Algorithm 5) and write expected.png, planned.png, drawn.png, the\n"
      "camera pictures, strokes.svg, log.csv, plots, metrics.json, scenario.yaml (the effective\n"
      "scenario) and report.html into the output folder. Exit status 0 when the drawing is done and\n"
      "meets the scenario's bounds, 2 when a bound is missed or the drawing cannot be judged, 1 on an\n"
      "error or an early stop, 130/143 when interrupted (Ctrl-C/SIGTERM; the folder is kept, marked).");
  run->add_option("SCENARIO", ro.scenario_path, "scenario file (YAML)")->required();
  run->add_option("--out", ro.out_dir, "output folder (default out/NAME)");
  // The same range as a scenario's seed field.
  auto* seed_option = run->add_option("--seed", seed, "seed of the run, instead of the scenario's")
                          ->check(CLI::Range(0, 1 << 30));
  run->add_option("--backend", ro.backend, "sim (the MuJoCo twin) or ros (the robot)")
      ->check(CLI::IsMember({"sim", "ros"}))
      ->capture_default_str();
  run->add_flag("--quiet", ro.quiet, "no progress line");
  run->add_flag("--yes", ro.yes, "ros: the robot may move without asking (otherwise asked on the terminal)");
  run->add_flag("--dry-run", ro.dry_run, "ros: everything but sending commands (the robot does not move)");
  run->add_option("--master", ro.master_uri, "ros: the ROS master URI, instead of ROS_MASTER_URI");

  std::string report_bag, report_out;
  CLI::App* report = app.add_subcommand(
      "report",
      "Rebuild a robot drawing's pictures, log, plots, metrics.json and report.html from the bag its run\n"
      "recorded (OUT/run.bag of `run --backend ros`).");
  report->add_option("BAG", report_bag, "the run's bag")->required()->check(CLI::ExistingFile);
  report->add_option("--out", report_out, "output folder")->required();

  std::vector<std::string> compare_scenarios;
  int compare_runs = 3;
  int compare_jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string compare_out;
  CLI::App* compare = app.add_subcommand(
      "compare",
      "Run a matrix of scenarios, each several times with its own seed, in parallel processes, and\n"
      "write compare.md and compare.csv (mean ± std, each drawing's controllers ranked by the score\n"
      "coverage - spurious_ink - min(chamfer_mm / 4 mm, 1) - (1 - pen_force_in_band_fraction) / 2,\n"
      "the match values beside the thesis's Tables 4 and 5) and compare.html (the drawn pictures in a\n"
      "grid, each run's score).");
  compare->add_option("SCENARIO", compare_scenarios, "scenario files")->required();
  compare->add_option("--runs", compare_runs, "runs per scenario")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  compare->add_option("--jobs", compare_jobs, "runs at once")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  compare->add_option("--out", compare_out, "output folder")->required();

  baxter::SweepOptions sw;
  sw.jobs = compare_jobs;
  CLI::App* sweep = app.add_subcommand(
      "sweep",
      "Run a sweep: the runs a sweep file describes (base scenarios, grid axes over any field, random\n"
      "axes drawn within bounds, draws per group, a master seed), as local processes, as one Slurm job\n"
      "array, or printed for another scheduler. Each run's folder (OUT/runs/NNNNNN) holds the scenario\n"
      "that reproduces it with `run`, and its result file; results.sqlite (one row per run) and\n"
      "sweep.html (distributions per group, the worst runs, which random axis matters) are written at\n"
      "the end. Run again, it skips the runs already done. Exit status as compare's.");
  sweep->add_option("SWEEP", sw.sweep_file, "sweep file (YAML)")->required();
  sweep->add_option("--out", sw.out_dir, "the sweep's folder")->required();
  sweep->add_option("--jobs", sw.jobs, "local runs at once")->check(CLI::Range(1, 64))->capture_default_str();
  sweep->add_flag("--slurm", sw.slurm, "submit one Slurm job array (sbatch --array) instead of local runs");
  sweep->add_flag("--print-only", sw.print_only,
                  "print the task list (one command a line) for another scheduler; then sweep-collect");
  sweep->add_flag("--no-wait", sw.no_wait,
                  "slurm: return once submitted (sweep-status, sweep-collect follow)");
  sweep->add_flag("--retry-failed", sw.retry_failed, "run again the runs that failed or missed their bounds");
  sweep
      ->add_option("--max-parallel", sw.max_parallel,
                   "slurm: at most this many tasks at once (--array=...%N)")
      ->check(CLI::Range(1, 100000));
  sweep->add_option("--partition", sw.partition, "slurm: sbatch --partition");
  sweep->add_option("--time", sw.time, "slurm: sbatch --time, each task's limit");
  sweep->add_option("--mem", sw.memory, "slurm: sbatch --mem, each task's memory");
  sweep->add_option("--sbatch-arg", sw.sbatch_args, "slurm: another argument for sbatch (repeatable)");
  sweep
      ->add_option("--keep", sw.keep,
                   "run folders kept whole: the failed runs and this many best and worst of "
                   "each group")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  sweep->add_option("--budget-mb", sw.budget_mb, "the other run folders trimmed to this size in all")
      ->check(CLI::Range(0.0, 1e9))
      ->capture_default_str();
  std::string task_dir;
  int task_index = 0;
  CLI::App* sweep_task = app.add_subcommand(
      "sweep-task",
      "Draw one run of a sweep by its index (what each local or Slurm task runs) and write its "
      "result file");
  sweep_task->add_option("DIR", task_dir, "the sweep's folder")->required();
  sweep_task->add_option("INDEX", task_index, "the run's index")->required()->check(CLI::Range(0, 1 << 30));
  std::string status_dir;
  CLI::App* sweep_status =
      app.add_subcommand("sweep-status", "A sweep's runs by status, and its queued Slurm tasks");
  sweep_status->add_option("DIR", status_dir, "the sweep's folder")->required();
  std::string collect_dir;
  int collect_keep = 3;
  double collect_budget = 2000.0;
  CLI::App* sweep_collect =
      app.add_subcommand("sweep-collect", "Gather a sweep's result files into results.sqlite and sweep.html");
  sweep_collect->add_option("DIR", collect_dir, "the sweep's folder")->required();
  sweep_collect->add_option("--keep", collect_keep, "as sweep's --keep")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  sweep_collect->add_option("--budget-mb", collect_budget, "as sweep's --budget-mb")
      ->check(CLI::Range(0.0, 1e9))
      ->capture_default_str();

  baxter::PlayOptions po;
  CLI::App* play = app.add_subcommand(
      "play",
      "Play tic-tac-toe against the robot (the thesis's section 9): the robot draws the board, then\n"
      "the game is played to its end, the robot choosing by minimax and drawing its marks, the person's\n"
      "marks found on the camera's front view of the sheet. In the twin a simulated person plays; on the\n"
      "robot the person at the terminal says who starts and presses Enter after each move. Cells are\n"
      "numbered 1 (top-left) to 9 (bottom-right), row by row, as seen in the front view (the board read\n"
      "from the robot's side). Writes board.png and move_NN_PLAYER.png (the front view after every\n"
      "move, with move_NN_person_detection.png), game.json (winner and moves), metrics.json (the\n"
      "drawing metrics of the board and of every mark) and report.html into the output folder.");
  play->add_option("--first", po.first,
                   "who starts: robot or person (default: person in the twin; on the robot, asked at the "
                   "terminal)")
      ->check(CLI::IsMember({"robot", "person"}));
  play->add_option("--mark", po.mark, "the person's mark, x or o; the robot plays the other")
      ->check(CLI::IsMember({"x", "o"}))
      ->capture_default_str();
  auto* opponent_option =
      play->add_option("--opponent", po.opponent,
                       "the simulated person's play: random, perfect (minimax) or script:CELLS, the person's "
                       "cells in turn (e.g. script:5,1,9; a scripted cell already taken is an error)")
          ->capture_default_str();
  play->add_option("--seed", po.seed, "seed of the twin and of the simulated person")
      ->check(CLI::Range(0, 1 << 30))
      ->capture_default_str();
  play->add_option("--backend", po.backend, "sim (the MuJoCo twin) or ros (the robot)")
      ->check(CLI::IsMember({"sim", "ros"}))
      ->capture_default_str();
  play->add_option("--out", po.out_dir, "output folder")->required();
  play->add_flag("--quiet", po.quiet, "no progress lines");

  // A word where the command belongs is a misspelt command, not a missing one.
  if (argc > 1 && argv[1][0] != '-') {
    std::string commands;
    bool known = false;
    for (const CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; })) {
      commands += (commands.empty() ? "" : ", ") + command->get_name();
      known = known || command->get_name() == argv[1];
    }
    if (!known) {
      std::cerr << "baxter-draw: unknown command '" << argv[1] << "' (commands: " << commands << ")\n";
      return 1;
    }
  }
  // Every refusal of the command line exits 1, as the help says; --help 0.
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }
  try {
    if (camera->parsed()) {
      baxter::renderScenePictures(out_dir, pose);
      return 0;
    }
    if (run->parsed()) {
      if (*seed_option) ro.seed = seed;
      if (ro.out_dir.empty()) ro.out_dir = "out/" + std::filesystem::path(ro.scenario_path).stem().string();
      const baxter::RunOutcome outcome = baxter::runScenario(ro);
      std::cout << baxter::outcomeLine(outcome) << "\n";
      const nlohmann::json& m = outcome.metrics;
      if (!m.value("completed", false)) {
        std::cerr << "baxter-draw: " << m.value("stop_reason", std::string("stopped early"))
                  << " (what was done is in " << outcome.out_dir << ")\n";
      }
      for (const std::string& v : outcome.violations) std::cerr << "baxter-draw: bound missed: " << v << "\n";
      return outcome.exitStatus();
    }
    if (report->parsed()) {
      const baxter::RunOutcome outcome = baxter::reportFromBag(report_bag, report_out);
      std::cout << baxter::outcomeLine(outcome)
                << (outcome.metrics.value("completed", false) ? "" : " (the drawing stopped early)") << "\n";
      for (const std::string& v : outcome.violations) std::cerr << "baxter-draw: bound missed: " << v << "\n";
      return outcome.metrics.value("completed", false) ? (outcome.violations.empty() ? 0 : 2) : 1;
    }
    if (compare->parsed()) {
      const std::string self = std::filesystem::canonical("/proc/self/exe").string();
      return baxter::compareScenarios(compare_scenarios, compare_runs, compare_jobs, compare_out, self);
    }
    if (sweep->parsed()) {
      const std::string self = std::filesystem::canonical("/proc/self/exe").string();
      return baxter::runSweep(sw, self);
    }
    if (sweep_task->parsed()) return baxter::runSweepTask(task_dir, task_index);
    if (sweep_status->parsed()) return baxter::sweepStatus(status_dir);
    if (sweep_collect->parsed()) return baxter::sweepCollect(collect_dir, collect_keep, collect_budget);
    if (strokes->parsed()) return runStrokes(so);
    if (play->parsed()) {
      po.opponent_given = opponent_option->count() > 0;
      const baxter::PlayOutcome outcome = baxter::playGame(po);
      std::cout << po.out_dir << "/report.html: " << outcome.game["winner"].get<std::string>() << " after "
                << outcome.game["moves"].size() << " moves, board coverage "
                << outcome.metrics["board"].value("coverage", 0.0) << ", "
                << outcome.game.value("robot_time_s", 0.0) << " s robot time in " << outcome.wall_time_s
                << " s\n";
      return 0;
    }
  } catch (const std::exception& e) {
    std::cerr << "baxter-draw: " << e.what() << "\n";
    if (baxter::interruptRequested()) return baxter::interruptExitStatus(baxter::interruptSignal());
    return 1;
  }
  return 1;
}
