// baxter-draw: the program people run. `camera` renders the scene (the
// left hand camera's picture of the sheet and an overview of the robot at
// the table); `strokes` plans a drawing: strokes from an image, an SVG or a
// built-in shape, ordered and timed, with pictures to check them by; `run`
// and `compare` draw scenarios, `sweep` many seeded, perturbed variants of
// them (locally or as a Slurm job array); `play` plays tic-tac-toe against the robot.
//
// This program is only the command line: it links none of the project's
// libraries, and loads the commands' (draw_commands.h) once it has read a
// command to do, so that --help or a refusal starts at once.
#include <dlfcn.h>
#include <signal.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <thread>

#include "draw_commands.h"
#include "planning/shapes.h"

namespace {

// The commands' library (draw_commands.h), found from where this program
// is (build/lib beside build/bin), whatever the working folder; throws one
// line when it cannot be loaded. Its functions are bound when first called
// (RTLD_LAZY), as a program's own libraries are, not all of those of its
// two hundred libraries at once.
using CommandEntry = int (*)(const baxter::DrawCommand&);
CommandEntry loadCommands() {
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe");
  const std::string path = (self.parent_path() / BAXTER_COMMANDS_LIBRARY).lexically_normal().string();
  void* library = dlopen(path.c_str(), RTLD_LAZY | RTLD_LOCAL);
  if (!library) throw std::runtime_error(std::string("cannot load the commands: ") + dlerror());
  const auto entry = reinterpret_cast<CommandEntry>(dlsym(library, "baxterDrawCommand"));
  if (!entry) throw std::runtime_error(path + " has no baxterDrawCommand: not this program's library");
  return entry;
}

}  // namespace

int main(int argc, char** argv) {
  // First of all, so that a stop asked for at any time is seen: Ctrl-C and
  // SIGTERM wait, blocked, until the commands' library installs its
  // handlers (baxterDrawCommand), which unblocks them.
  sigset_t stops;
  sigemptyset(&stops);
  sigaddset(&stops, SIGINT);
  sigaddset(&stops, SIGTERM);
  sigprocmask(SIG_BLOCK, &stops, nullptr);
  baxter::DrawCommand command;
  CLI::App app{"baxter-draw: Baxter drawing with a pen, in the twin or on the robot"};
  app.require_subcommand(1);
  CLI::App* camera = app.add_subcommand("camera", "Render the left hand camera's picture of the scene");
  camera->add_option("--out", command.camera_out, "output folder")->capture_default_str();
  camera->add_option("--pose", command.camera_pose, "named pose of models/poses.yaml")->capture_default_str();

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
  baxter::StrokesOptions& so = command.strokes;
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

  baxter::RunOptions& ro = command.run;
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
  auto* calibration_option =
      run->add_option(
             "--calibration", ro.calibration_file,
             "a calibration file (calibrate's calibration.yaml): the hand camera's mount and the pen's tip "
             "the drawing runs with")
          ->check(CLI::ExistingFile);
  run->add_flag(
         "--calibrate", ro.calibrate,
         "calibrate the hand camera and the pen first, in the same run (small circles drawn around the "
         "drawing, on the same sheet; blanked where the drawing is judged)")
      ->excludes(calibration_option);

  baxter::RunOptions& co = command.calibrate;
  int calibrate_seed = 0;
  CLI::App* calibrate = app.add_subcommand(
      "calibrate",
      "Calibrate the rig by drawing: the hand camera looks at the sheet from several poses of the left\n"
      "arm (its mount, eye in hand), then the pen draws small circles at known places and the camera\n"
      "finds them (the pen tip's offset). Writes calibration.yaml (for run --calibration), "
      "calibration.json,\n"
      "calibration_views.png and calibration_marks.png into the output folder. Exit status 0 when\n"
      "calibrated, 1 when not (calibration.json says why).");
  calibrate
      ->add_option("SCENARIO", co.scenario_path,
                   "scenario file (YAML): its sheet, controller and "
                   "session.calibration")
      ->required();
  calibrate->add_option("--out", co.out_dir, "output folder (default out/NAME-calibration)");
  auto* calibrate_seed_option =
      calibrate->add_option("--seed", calibrate_seed, "seed of the twin, instead of the scenario's")
          ->check(CLI::Range(0, 1 << 30));
  calibrate->add_option("--backend", co.backend, "sim (the MuJoCo twin) or ros (the robot)")
      ->check(CLI::IsMember({"sim", "ros"}))
      ->capture_default_str();
  calibrate->add_flag("--quiet", co.quiet, "no progress line");
  calibrate->add_flag("--yes", co.yes,
                      "ros: the robot may move without asking (otherwise asked on the terminal)");
  calibrate->add_option("--master", co.master_uri, "ros: the ROS master URI, instead of ROS_MASTER_URI");

  CLI::App* report = app.add_subcommand(
      "report",
      "Rebuild a robot drawing's pictures, log, plots, metrics.json and report.html from the bag its run\n"
      "recorded (OUT/run.bag of `run --backend ros`).");
  report->add_option("BAG", command.report_bag, "the run's bag")->required()->check(CLI::ExistingFile);
  report->add_option("--out", command.report_out, "output folder")->required();
  report
      ->add_option("--truth", command.report_truth,
                   "the folder of the served twin's truth (baxter-twin-ros --truth-out): the drawing is\n"
                   "judged by its true ink and sheet as a direct simulation is (truth_* metrics)")
      ->check(CLI::ExistingDirectory);

  command.compare_jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  CLI::App* compare = app.add_subcommand(
      "compare",
      "Run a matrix of scenarios, each several times with its own seed, in parallel processes, and\n"
      "write compare.md and compare.csv (mean ± std, each drawing's controllers ranked by the score\n"
      "coverage - spurious_ink - min(chamfer_mm / 4 mm, 1) - (1 - pen_force_in_band_fraction) / 2,\n"
      "the match values beside the thesis's Tables 4 and 5) and compare.html (the drawn pictures in a\n"
      "grid, each run's score).");
  compare->add_option("SCENARIO", command.compare_scenarios, "scenario files")->required();
  compare->add_option("--runs", command.compare_runs, "runs per scenario")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  compare->add_option("--jobs", command.compare_jobs, "runs at once")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  compare->add_option("--out", command.compare_out, "output folder")->required();

  baxter::SweepOptions& sw = command.sweep;
  sw.jobs = command.compare_jobs;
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
  CLI::App* sweep_task = app.add_subcommand(
      "sweep-task",
      "Draw one run of a sweep by its index (what each local or Slurm task runs) and write its "
      "result file");
  sweep_task->add_option("DIR", command.task_dir, "the sweep's folder")->required();
  sweep_task->add_option("INDEX", command.task_index, "the run's index")
      ->required()
      ->check(CLI::Range(0, 1 << 30));
  CLI::App* sweep_status =
      app.add_subcommand("sweep-status", "A sweep's runs by status, and its queued Slurm tasks");
  sweep_status->add_option("DIR", command.status_dir, "the sweep's folder")->required();
  CLI::App* sweep_collect =
      app.add_subcommand("sweep-collect", "Gather a sweep's result files into results.sqlite and sweep.html");
  sweep_collect->add_option("DIR", command.collect_dir, "the sweep's folder")->required();
  sweep_collect->add_option("--keep", command.collect_keep, "as sweep's --keep")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  sweep_collect->add_option("--budget-mb", command.collect_budget, "as sweep's --budget-mb")
      ->check(CLI::Range(0.0, 1e9))
      ->capture_default_str();

  baxter::PlayOptions& po = command.play;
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
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
      commands += (commands.empty() ? "" : ", ") + sub->get_name();
      known = known || sub->get_name() == argv[1];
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
  // What the command needs of its command line beyond the options.
  if (*seed_option) ro.seed = seed;
  if (run->parsed() && ro.out_dir.empty())
    ro.out_dir = "out/" + std::filesystem::path(ro.scenario_path).stem().string();
  if (*calibrate_seed_option) co.seed = calibrate_seed;
  if (calibrate->parsed() && co.out_dir.empty())
    co.out_dir = "out/" + std::filesystem::path(co.scenario_path).stem().string() + "-calibration";
  po.opponent_given = opponent_option->count() > 0;
  command.name = app.get_subcommands().front()->get_name();
  try {
    return loadCommands()(command);
  } catch (const std::exception& e) {
    std::cerr << "baxter-draw: " << e.what() << "\n";
    return 1;
  }
}
