#include "draw_run.h"

#include <signal.h>
#include <time.h>
#include <unistd.h>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "backend/truth_snapshot.h"
#include "backends.h"
#include "compare_output.h"
#include "compare_pool.h"
#include "draw_sweep.h"
#include "io/interrupt.h"
#include "io/result_folder.h"
#include "io/text_file.h"
#include "model/model_files.h"
#include "report/calibration_report.h"
#include "report/drawing_report.h"
#include "session/drawing_run.h"
#include "sweep/sweep_plan.h"
#include "sweep/sweep_results.h"

namespace baxter {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

// One line of progress on a terminal, redrawn in place; elsewhere a line
// every tenth of the way.
class ProgressLine {
 public:
  explicit ProgressLine(bool quiet) : quiet_(quiet), terminal_(isatty(fileno(stderr))) {}
  ~ProgressLine() {
    if (!quiet_ && terminal_ && shown_) std::fprintf(stderr, "\n");
  }
  void operator()(const SessionProgress& p) {
    if (quiet_) return;
    const int percent = static_cast<int>(p.fraction * 100);
    if (terminal_) {
      std::fprintf(stderr, "\r  %-26s %3d %%   robot time %6.1f s", p.phase.c_str(), percent, p.time);
      std::fflush(stderr);
      shown_ = true;
    } else if (p.phase != phase_ || percent / 10 != decile_) {
      std::fprintf(stderr, "  %s %d %% (robot time %.1f s)\n", p.phase.c_str(), percent, p.time);
      phase_ = p.phase;
      decile_ = percent / 10;
    }
  }

 private:
  bool quiet_, terminal_;
  bool shown_ = false;
  std::string phase_;
  int decile_ = -1;
};

// A number of the metrics, or nothing when it is missing or null.
std::optional<double> metric(const nlohmann::json& m, const char* key) {
  if (!m.contains(key) || !m[key].is_number()) return std::nullopt;
  return m[key].get<double>();
}

std::string fixed(std::optional<double> value, int precision) {
  if (!value) return "n/a";
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", precision, *value);
  return text;
}

std::string general(std::optional<double> value) {
  if (!value) return "n/a";
  char text[64];
  std::snprintf(text, sizeof text, "%.4g", *value);
  return text;
}

ResultState resultState(const SessionResult& session) {
  if (session.interrupted_by != 0 || interruptRequested()) return ResultState::kInterrupted;
  if (session.failure != SessionFailure::kNone) return ResultState::kFailed;
  return session.completed ? ResultState::kComplete : ResultState::kStopped;
}

// The figures of the whole process up to now, in the metrics.
void stampWallTime(nlohmann::json& metrics, double wall_time_s) {
  metrics["wall_time_s"] = wall_time_s;
  const double sim = metrics.value("sim_time_s", 0.0);
  metrics["real_time_factor"] = wall_time_s > 0 ? sim / wall_time_s : 0.0;
}

// The backend's options a run and a calibration share: the scenario's twin
// and tick, and the command line's ROS settings.
BackendOptions backendOptionsFor(const Scenario& scenario, const RunOptions& options) {
  BackendOptions backend_options;
  backend_options.twin = scenario.twin;
  backend_options.control_period = scenario.control_period;
  backend_options.master_uri = options.master_uri;
  backend_options.dry_run = options.dry_run;
  backend_options.yes = options.yes;
  backend_options.quiet = options.quiet;
  return backend_options;
}

// What a run or a calibration is done on: the opened backend, with the
// progress line.
DrawingRunSetup runSetupOf(OpenedBackend& backend, ProgressLine& progress) {
  DrawingRunSetup setup;
  setup.robot = &backend.robot();
  setup.model = &backend.model();
  setup.poses = &backend.poses();
  setup.truth = backend.truth();
  setup.progress = std::ref(progress);
  return setup;
}

// Where run --calibrate keeps the calibration's files until they go into
// the run's folder: beside it, named by the process.
std::string calibrationFolderFor(const std::string& target) {
  const fs::path out(target);
  const fs::path kept = (out.has_parent_path() ? out.parent_path() : fs::path(".")) /
                        (out.filename().string() + ".calibration-" + std::to_string(getpid()));
  fs::create_directories(kept);
  return kept.string();
}

}  // namespace

// Seconds since this process started, by its start time in /proc/self/stat
// (clock ticks of the boot-time clock), so that the wall time includes
// loading the program and its libraries; secondsSince(fallback) when that
// cannot be read.
double secondsSinceProcessStart(Clock::time_point fallback) {
  const double since_fallback = secondsSince(fallback);
  std::ifstream in("/proc/self/stat");
  std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t name_end = stat.rfind(')');
  timespec now{};
  const long ticks_per_second = sysconf(_SC_CLK_TCK);
  if (name_end == std::string::npos || ticks_per_second <= 0 || clock_gettime(CLOCK_BOOTTIME, &now) != 0)
    return since_fallback;
  std::istringstream fields(stat.substr(name_end + 1));
  std::string field;
  for (int i = 3; i < 22 && fields >> field;) ++i;  // fields 3 to 21: state ... itrealvalue
  unsigned long long start_ticks = 0;
  if (!(fields >> start_ticks)) return since_fallback;
  const double seconds = static_cast<double>(now.tv_sec) + now.tv_nsec * 1e-9 -
                         static_cast<double>(start_ticks) / static_cast<double>(ticks_per_second);
  // A clock that disagrees with the program's own (another time namespace)
  // is not trusted.
  return seconds >= since_fallback && seconds < since_fallback + 600 ? seconds : since_fallback;
}

int RunOutcome::exitStatus() const {
  if (interruptRequested()) return interruptExitStatus(interruptSignal());
  if (metrics.value("interrupted", false)) {
    const int signal_number = metrics.value("interrupt_signal", SIGINT);
    return interruptExitStatus(signal_number);
  }
  if (!metrics.value("completed", false)) return exit_status::kError;
  return violations.empty() ? exit_status::kPassed : exit_status::kDrawingFailed;
}

std::string outcomeLine(const RunOutcome& outcome) {
  const nlohmann::json& m = outcome.metrics;
  std::ostringstream line;
  line << outcome.out_dir << "/report.html: ";
  if (!m.value("failure", std::string()).empty()) {
    line << "FAILED (" << m.value("failure", std::string()) << "), ";
  }
  if (metric(m, "chamfer_mm")) {
    line << "chamfer " << fixed(metric(m, "chamfer_mm"), 2) << " mm, coverage "
         << fixed(metric(m, "coverage"), 3) << ", match " << general(metric(m, "match_expected_drawn"))
         << ", ";
  } else {
    line << "no picture of the drawing, ";
  }
  line << "force in band " << fixed(metric(m, "pen_force_in_band_fraction"), 2) << ", "
       << fixed(metric(m, "sim_time_s"), 1) << " s robot time in " << fixed(metric(m, "wall_time_s"), 1)
       << " s";
  return line.str();
}

RunOutcome runScenario(const RunOptions& options) {
  const auto wall_start = Clock::now();
  Scenario scenario = loadScenario(options.scenario_path);
  if (options.seed) {
    scenario.twin.seed = static_cast<std::uint64_t>(*options.seed);
    scenario.effective["seed"] = *options.seed;
  }
  if (options.dry_run) {
    // The robot does not move: waiting above each stroke for it to settle
    // would only run into the timeout, stroke after stroke.
    scenario.planning.settle_distance = 0.0;
    scenario.effective["planning"]["settle_distance"] = 0.0;
    scenario.planning.landing_timeout = 0.0;  // nor on each first point for a force that cannot come
    scenario.effective["planning"]["landing_timeout"] = 0.0;
  }
  // The folder and the calibration file are checked before any work, so
  // that nothing is lost.
  const std::string target = checkResultTarget(options.out_dir);
  std::optional<RigCalibration> calibration;
  if (!options.calibration_file.empty()) calibration = loadRigCalibration(options.calibration_file);
  std::map<std::string, double> phases;
  auto lap = Clock::now();
  // Starting the program, loading its libraries and the scenario.
  phases["start"] = secondsSinceProcessStart(wall_start);
  auto mark = [&](const std::string& phase) {
    phases[phase] = secondsSince(lap);
    lap = Clock::now();
  };
  StrokePlan plan = planScenario(scenario);
  for (const std::string& note : plan.notes) std::cerr << "note: " << note << "\n";
  mark("plan_strokes");

  BackendOptions backend_options = backendOptionsFor(scenario, options);
  backend_options.motor_torques = options.motor_torques;
  backend_options.motion_plan = "draw '" + scenario.name + "' with the right arm";
  if (options.backend == "ros") {
    const fs::path out(target);
    backend_options.bag_path = ((out.has_parent_path() ? out.parent_path() : fs::path(".")) /
                                (out.filename().string() + ".recording-" + std::to_string(getpid()) + ".bag"))
                                   .string();
  }
  RunOutcome outcome;
  std::map<std::string, std::string> files;
  std::string calibration_kept;  // run --calibrate's files, until they are in the folder
  DrawingRunResult run;
  try {
    std::unique_ptr<OpenedBackend> backend = openBackend(options.backend, backend_options);
    mark(options.backend == "ros" ? "connect" : "build_twin");
    ProgressLine progress(options.quiet);
    DrawingRunSetup setup = runSetupOf(*backend, progress);
    if (options.calibrate) {
      // The rig first, its marks around the drawing; the files go into the
      // run's folder with the rest.
      const RigCalibrationRun calibrated = calibrateForScenario(
          scenario, setup, calibrationMarkPlacesAround(scenario.calibration, plan.strokes, scenario.sheet));
      mark("calibrate");
      const std::string kept = calibration_kept = calibrationFolderFor(target);
      const nlohmann::json figures = calibrationFigures(calibrated, setup.truth);
      for (const std::string& name : writeCalibrationFiles(kept, calibrated, scenario.calibration, figures))
        files[name] = (fs::path(kept) / name).string();
      if (!calibrated.calibrated)
        throw std::runtime_error("the rig's calibration failed: " + calibrated.failure +
                                 " (its pictures are in " + kept + ")");
      calibration = calibrated.calibration;
      for (const CalibrationMark& m : calibrated.marks)
        setup.blanked_marks.push_back(m.found ? m.seen : m.planned);
    }
    if (calibration) setup.calibration = &*calibration;
    run = runDrawing(scenario, std::move(plan), setup);
    mark("session");
    backend->finishDrawing(run, run.metrics, files);
  } catch (const std::exception& e) {
    std::error_code error;
    if (!backend_options.bag_path.empty() && fs::exists(backend_options.bag_path, error))
      throw std::runtime_error(std::string(e.what()) + " (the recording is in " + backend_options.bag_path +
                               ")");
    throw;
  }
  // The backend is closed here (a bag is complete before it moves).
  mark("close_backend");
  const bool passed = run.passed();
  outcome.metrics = std::move(run.metrics);
  outcome.violations = std::move(run.violations);
  if (run.session.interrupted_by) outcome.metrics["interrupt_signal"] = run.session.interrupted_by;
  for (const auto& [phase, seconds] : phases) outcome.metrics["wall_time_breakdown_s"][phase] = seconds;
  outcome.metrics["passed"] = passed;
  if (!passed) outcome.metrics["failure"] = failureOf(run.session, outcome.violations);
  if (!outcome.violations.empty()) outcome.metrics["bounds_missed"] = outcome.violations;
  run.context.versions = libraryVersions();
  run.context.extra_files = files;
  outcome.metrics["versions"] = run.context.versions;
  ResultFolder folder(target);
  folder.mark(resultState(run.session));  // before metrics.json, the last file
  const auto writing_start = Clock::now();
  // The whole run, from the program's start to the last file's first byte.
  auto stamp = [&](nlohmann::json& metrics) {
    metrics["wall_time_breakdown_s"]["write_results"] = secondsSince(writing_start);
    stampWallTime(metrics, secondsSinceProcessStart(wall_start));
  };
  outcome.metrics =
      writeRunOutputs(folder.path(), run.session, std::move(outcome.metrics), run.context, stamp);
  folder.finish(resultState(run.session));
  if (!calibration_kept.empty()) {
    std::error_code error;
    fs::remove(calibration_kept, error);  // empty now: its files are in the folder
  }
  outcome.out_dir = target;
  return outcome;
}

RunOutcome calibrateScenario(const RunOptions& options) {
  const auto wall_start = Clock::now();
  Scenario scenario = loadScenario(options.scenario_path);
  if (options.seed) {
    scenario.twin.seed = static_cast<std::uint64_t>(*options.seed);
    scenario.effective["seed"] = *options.seed;
  }
  const std::string target = checkResultTarget(options.out_dir);
  BackendOptions backend_options = backendOptionsFor(scenario, options);
  backend_options.motion_plan =
      "calibrate the hand camera (left arm) and the pen (right arm, drawing " +
      std::to_string(calibrationMarkPlaces(scenario.calibration, Eigen::Vector2d::Zero()).size()) +
      " small circles) for '" + scenario.name + "'";
  std::unique_ptr<OpenedBackend> backend = openBackend(options.backend, backend_options);
  ProgressLine progress(options.quiet);
  DrawingRunSetup setup = runSetupOf(*backend, progress);
  const Eigen::Vector2d centre =
      Eigen::Vector2d(scenario.input.centre_mm[0], scenario.input.centre_mm[1]) / 1000;
  const RigCalibrationRun run =
      calibrateForScenario(scenario, setup, calibrationMarkPlaces(scenario.calibration, centre));
  RunOutcome outcome;
  outcome.metrics = calibrationFigures(run, setup.truth);
  outcome.metrics["backend"] = setup.robot->description();
  outcome.metrics["scenario"] = scenario.name;
  outcome.metrics["seed"] = scenario.twin.seed;
  outcome.metrics["completed"] = run.calibrated;
  outcome.metrics["passed"] = run.calibrated;
  if (!run.calibrated) outcome.metrics["stop_reason"] = run.failure;
  ResultFolder folder(target);
  writeTextFileAtomically((fs::path(folder.path()) / "scenario.yaml").string(),
                          effectiveScenarioText(scenario));
  stampWallTime(outcome.metrics, secondsSinceProcessStart(wall_start));
  writeCalibrationFiles(folder.path(), run, scenario.calibration, outcome.metrics);
  folder.finish(run.calibrated ? ResultState::kComplete : ResultState::kFailed);
  outcome.out_dir = target;
  return outcome;
}

RunOutcome reportFromBag(const std::string& bag_path, const std::string& out_dir,
                         const std::string& truth_dir) {
  const auto wall_start = Clock::now();
  const std::string target = checkResultTarget(out_dir);
  std::optional<TruthSnapshot> truth;
  if (!truth_dir.empty()) truth = TruthSnapshot::load(truth_dir);
  RecordedRun record = readRecordedRun(bag_path);
  // The scenario as it was run, from the bag.
  Scenario scenario;
  try {
    scenario = loadScenarioText(record.scenario_yaml, bag_path, fs::path(bag_path).parent_path().string());
  } catch (const std::exception& e) {
    throw std::runtime_error(bag_path + ": the recorded scenario does not load: " + e.what());
  }
  scenario.file = bag_path;
  const JointPoses poses = JointPoses::load(defaultPosesPath());
  SessionConfig config = sessionConfig(scenario, poses);
  // The marks of a calibration drawn beside the drawing, as the run blanked them.
  config.front_view.blanked_marks = record.result.view.blanked_marks;
  DrawingSession::evaluate(record.result, record.trajectory, config, truth ? &*truth : nullptr);
  RunContext context;
  context.scenario = &scenario;
  context.effective_scenario = record.scenario_yaml;
  context.versions = libraryVersions();
  if (truth) {
    context.have_truth = true;
    context.true_rMo = truth->trueSheetPose();
  }
  RunOutcome outcome;
  outcome.metrics = drawingMetrics(record.result, context);
  outcome.metrics["real_time_factor"] = 1.0;  // a recording of a real-time run
  outcome.metrics["report_from"] = bag_path;
  if (truth) {
    outcome.metrics["truth_from"] = fs::absolute(truth_dir).lexically_normal().string();
    outcome.metrics["truth_time_s"] = truth->time();
  }
  nlohmann::json counts;
  for (const auto& [topic, count] : record.topic_counts) counts[topic] = count;
  outcome.metrics["recorded_messages"] = counts;
  outcome.violations = boundViolations(outcome.metrics, scenario);
  const bool passed = record.result.completed && outcome.violations.empty();
  outcome.metrics["passed"] = passed;
  if (!passed) outcome.metrics["failure"] = failureOf(record.result, outcome.violations);
  if (!outcome.violations.empty()) outcome.metrics["bounds_missed"] = outcome.violations;
  outcome.metrics["wall_time_s"] = record.result.session_time_s;
  ResultFolder folder(target);
  folder.mark(resultState(record.result));
  auto stamp = [&](nlohmann::json& metrics) { metrics["report_wall_time_s"] = secondsSince(wall_start); };
  outcome.metrics = writeRunOutputs(folder.path(), record.result, std::move(outcome.metrics), context, stamp);
  folder.finish(resultState(record.result));
  outcome.out_dir = target;
  return outcome;
}

int compareScenarios(const std::vector<std::string>& scenarios, int runs, int jobs,
                     const std::string& out_dir, const std::string& program) {
  CompareSummary summary;
  summary.runs = runs;
  summary.jobs = jobs;
  // compare is a sweep of the scenarios with no axes, run r of each at its
  // scenario's seed + r.
  YAML::Emitter sweep;
  sweep << YAML::BeginMap << YAML::Key << "name" << YAML::Value << "compare" << YAML::Key << "scenarios"
        << YAML::Value << YAML::BeginSeq;
  for (const std::string& path : scenarios) {
    const Scenario s = loadScenario(path);  // every file checked before any run
    if (summary.controller_of.count(s.name))
      throw std::runtime_error(path + ": a second scenario named " + s.name);
    summary.controller_of[s.name] = controllerTypeName(s.controller.type);
    summary.names.push_back(s.name);
    sweep << fs::absolute(path).string();
  }
  sweep << YAML::EndSeq << YAML::Key << "draws" << YAML::Value << runs << YAML::Key << "seeds" << YAML::Value
        << "scenario" << YAML::EndMap;
  const SweepPlan plan = loadSweepText(sweep.c_str(), "compare", fs::current_path().string());
  ResultFolder result(out_dir);  // refuses what is not ours before any run
  const fs::path root(result.path());
  writeSweepPlanFiles(plan, root.string());
  std::vector<int> all;
  for (const SweepRun& run : plan.runs) all.push_back(run.index);
  const auto start = Clock::now();
  std::vector<CompareJob>& queue = summary.jobs_run;
  queue = runSweepTasksLocally(plan, root.string(), all, jobs, program, "compare");
  const SweepCollection collection = collectSweep(root.string());

  // Aggregate the runs that finished their drawing (passed or bounds missed).
  for (size_t i = 0; i < queue.size(); ++i) {
    CompareJob& job = queue[i];
    const SweepRunResult& r = collection.results[static_cast<size_t>(job.index)];
    // The task exits 0 once it has written its result; the run's own
    // status is in the result.
    if (job.done && job.exit.started && job.exit.signal == 0 && job.exit.exit_code == 0) {
      if (r.status == sweep_status::kFailedBounds)
        job.exit.exit_code = exit_status::kDrawingFailed;
      else if (r.status == sweep_status::kError || r.status == sweep_status::kNotRun)
        job.exit.exit_code = exit_status::kError;
      else if (r.status == sweep_status::kInterrupted)
        job.exit.exit_code = interruptExitStatus(interruptSignal() ? interruptSignal() : SIGINT);
    }
    if (!job.drew() || !r.metrics.is_object()) {
      summary.failed.push_back(i);
      continue;
    }
    if (job.exit.exit_code == exit_status::kDrawingFailed) summary.missed.push_back(i);
    summary.stats[job.name].addRun(r.metrics);
  }
  summary.seconds = secondsSince(start);
  const std::string md = compareMarkdown(summary);
  writeTextFileAtomically((root / "compare.md").string(), md);
  writeTextFileAtomically((root / "compare.csv").string(), compareCsv(summary));
  writeTextFileAtomically((root / "compare.html").string(), compareHtml(summary));
  // The sweep's own outputs too: one row per run, and the distributions.
  writeSweepDatabase(collection, (root / "results.sqlite").string());
  const std::string plots_note = writeSweepReport(collection, root.string());
  if (!plots_note.empty()) std::cerr << "baxter-draw: " << plots_note << "\n";
  const int signal_number = interruptSignal();
  result.finish(signal_number ? ResultState::kInterrupted : ResultState::kComplete);
  std::cout << md;
  if (signal_number) return interruptExitStatus(signal_number);
  if (!summary.failed.empty()) return exit_status::kError;
  return summary.missed.empty() ? exit_status::kPassed : exit_status::kDrawingFailed;
}

}  // namespace baxter
