#include "draw_run.h"

#include <sys/wait.h>
#include <unistd.h>
#include <visp3/core/vpConfig.h>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <opencv2/core/version.hpp>
#include <sstream>
#include <stdexcept>

#include "control/controller_factory.h"
#include "model/model_files.h"
#include "mujoco_twin.h"
#include "report/drawing_report.h"
#ifdef BAXTER_HAVE_ROS
#include "ros_backend.h"
#include "ros_recording.h"
#endif
#include "io/text_file.h"
#include "planning/stroke_files.h"

namespace baxter {

namespace fs = std::filesystem;

std::string strokeInput(const Scenario& s) {
  const DrawingInput& in = s.input;
  if (in.kind != "shape") return in.path;
  std::ostringstream spec;
  spec << "shape:";
  if (in.shape == "rectangle")
    spec << "rectangle:" << in.width_mm << "x" << in.height_mm;
  else if (in.shape == "circle")
    spec << "circle:" << in.diameter_mm;
  else if (in.shape == "smiley")
    spec << "smiley:" << in.size_mm;
  else if (in.shape == "board")
    spec << "board:" << in.width_mm;
  else if (in.shape == "cross")
    spec << "cross:" << in.diameter_mm;
  else
    spec << "circle-mark:" << in.diameter_mm;
  return spec.str();
}

StrokePlanConfig strokePlanConfig(const Scenario& s) {
  StrokePlanConfig config;
  config.centre = Eigen::Vector2d(s.input.centre_mm[0], s.input.centre_mm[1]) / 1000.0;
  if (s.input.kind != "shape") {
    if (s.input.mm_per_px > 0) {
      config.metres_per_pixel = s.input.mm_per_px / 1000.0;
    } else {
      config.fit_size = Eigen::Vector2d(s.input.size_mm / 1000.0, 0.0);
    }
  }
  config.extraction.threshold = s.input.threshold;
  config.ordering = s.planning.order == "keep"       ? StrokeOrdering::kAsGiven
                    : s.planning.order == "optimise" ? StrokeOrdering::kShortestTravel
                                                     : StrokeOrdering::kAutomatic;
  StrokeTimingConfig& t = config.timing;
  t.method = s.planning.timing == "thesis" ? TimingMethod::kThesisConstantSpeed : TimingMethod::kSpeedProfile;
  t.period = s.twin.control_period;
  t.max_drawing_speed = s.planning.max_speed;
  t.max_acceleration = s.planning.max_acceleration;
  t.hover_height = s.planning.hover_height;
  t.landing_height = std::min(t.landing_height, t.hover_height);
  t.pen_up_speed = s.planning.travel_speed;
  config.sheet = s.twin.scene.sheet;
  return config;
}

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

void checkWritable(const std::string& directory) {
  const fs::path target(directory);
  const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code error;
  fs::create_directories(parent, error);
  const fs::path probe = parent / (".baxter-draw-probe-" + std::to_string(getpid()));
  FILE* f = std::fopen(probe.c_str(), "w");
  if (!f) throw std::runtime_error(directory + ": the output folder cannot be written");
  std::fclose(f);
  fs::remove(probe, error);
}

}  // namespace

namespace {

using Clock = std::chrono::steady_clock;

// The session's settings for a scenario on a robot whose poses are known.
SessionConfig sessionConfig(const Scenario& scenario, const JointPoses& poses) {
  SessionConfig config;
  config.initial_pose = poses.get(scenario.twin.initial_pose);
  config.sheet = scenario.twin.scene.sheet;
  config.contact_force_min = scenario.controller.velocity.contact_force_min;
  config.contact_force_max = scenario.controller.velocity.contact_force_max;
  return config;
}

Scenario loadRunScenario(const RunOptions& options) {
  Scenario scenario = loadScenario(options.scenario_path);
  if (options.seed) {
    scenario.twin.seed = static_cast<std::uint64_t>(*options.seed);
    scenario.effective["seed"] = *options.seed;
  }
  return scenario;
}

#ifdef BAXTER_HAVE_ROS
RunOutcome driveRos(const RunOptions& options, Scenario& scenario, const StrokePlan& plan,
                    std::map<std::string, double>& phases, Clock::time_point wall_start, const fs::path& bag,
                    std::unique_ptr<RosBaxter>& robot);

RunOutcome runOnRos(const RunOptions& options, Scenario& scenario, const StrokePlan& plan,
                    std::map<std::string, double>& phases, Clock::time_point wall_start) {
  const fs::path out(options.out_dir);
  const fs::path bag = (out.has_parent_path() ? out.parent_path() : fs::path(".")) /
                       (out.filename().string() + ".recording-" + std::to_string(getpid()) + ".bag");
  RosBackendOptions ros_options;
  ros_options.master_uri = options.master_uri;
  ros_options.dry_run = options.dry_run;
  ros_options.control_period = scenario.twin.control_period;
  ros_options.bag_path = bag.string();
  const auto connect_start = Clock::now();
  std::unique_ptr<RosBaxter> robot = RosBaxter::connect(ros_options);
  phases["connect"] = std::chrono::duration<double>(Clock::now() - connect_start).count();
  try {
    return driveRos(options, scenario, plan, phases, wall_start, bag, robot);
  } catch (const std::exception& e) {
    robot.reset();  // the robot stopped, the bag closed
    std::error_code error;
    if (fs::exists(bag, error))
      throw std::runtime_error(std::string(e.what()) + " (the recording is in " + bag.string() + ")");
    throw;
  }
}

RunOutcome driveRos(const RunOptions& options, Scenario& scenario, const StrokePlan& plan,
                    std::map<std::string, double>& phases, Clock::time_point wall_start, const fs::path& bag,
                    std::unique_ptr<RosBaxter>& robot) {
  if (!options.quiet) {
    std::cerr << "baxter-draw: connected to " << robot->description() << "; model from "
              << robot->modelSource() << "\n";
  }
  if (!options.yes && !options.dry_run)
    confirmMotion(*robot, "draw '" + scenario.name + "' with the right arm");
  if (!options.dry_run) robot->enable();
  const RobotModel& model = robot->model();
  std::unique_ptr<DrawingController> controller =
      makeController(scenario.controller, model.armChain("base", "right_pen_tip"));
  const JointPoses poses = JointPoses::load(defaultPosesPath());
  DrawingSession session(*robot, model, sessionConfig(scenario, poses));
  ProgressLine progress(options.quiet);
  const auto lap = Clock::now();
  const SessionResult result = session.run(plan.trajectory, *controller, std::ref(progress));
  phases["session"] = std::chrono::duration<double>(Clock::now() - lap).count();
  robot->exitControlMode();
  const std::string effective = effectiveScenarioText(scenario);
  robot->recordSession(effective, plan.trajectory, result);

  RunContext context;
  context.scenario = &scenario;
  context.effective_scenario = effective;
  context.strokes_svg = strokesSvg(plan.strokes, scenario.twin.scene.sheet);
  context.versions = libraryVersions();
  context.wall_time_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  context.extra_files["run.bag"] = bag.string();
  RunOutcome outcome;
  outcome.metrics = drawingMetrics(result, context);
  outcome.violations = boundViolations(outcome.metrics, scenario);
  const RosLoopFigures loop = robot->loopFigures();
  outcome.metrics["backend"] = robot->description();
  outcome.metrics["ros_ticks"] = loop.ticks;
  outcome.metrics["ros_missed_ticks"] = loop.missed_ticks;
  outcome.metrics["ros_max_tick_gap_ms"] = loop.max_tick_gap_ms;
  outcome.metrics["ros_max_state_age_ms"] = loop.max_state_age_ms;
  outcome.metrics["ros_realtime_scheduling"] = loop.realtime;
  for (const auto& [phase, seconds] : phases) outcome.metrics["wall_time_breakdown_s"][phase] = seconds;
  robot.reset();  // closes the bag
  writeRunOutputs(options.out_dir, result, outcome.metrics, context);
  return outcome;
}
#endif

}  // namespace

void confirmMotion(const RobotBackend& robot, const std::string& plan) {
  if (!isatty(fileno(stdin))) {
    throw std::runtime_error(
        "the robot would move, and nobody confirmed it: pass --yes, or run on a terminal to be asked");
  }
  std::cerr << "baxter-draw: " << robot.description() << " will move both arms to their drawing pose and "
            << plan << ". Is the space around the robot clear? Type yes: " << std::flush;
  std::string answer;
  std::getline(std::cin, answer);
  if (answer != "yes" && answer != "y") throw std::runtime_error("not confirmed: nothing moved");
}

std::map<std::string, std::string> libraryVersions() {
  std::map<std::string, std::string> versions{
      {"opencv", CV_VERSION},
      {"visp", std::to_string(VISP_VERSION_MAJOR) + "." + std::to_string(VISP_VERSION_MINOR) + "." +
                   std::to_string(VISP_VERSION_PATCH)}};
  versions["mujoco"] = mujocoVersion();
  return versions;
}

RunOutcome runScenario(const RunOptions& options) {
  const auto wall_start = Clock::now();
  if (options.backend != "sim" && options.backend != "ros") {
    throw std::runtime_error("--backend " + options.backend + ": not a backend (sim or ros)");
  }
#ifndef BAXTER_HAVE_ROS
  if (options.backend == "ros") {
    throw std::runtime_error(
        "--backend ros: this build has no ROS backend (roscpp was not found when it was configured; "
        "tools/install-dependencies.sh installs it, then rebuild)");
  }
#endif
  Scenario scenario = loadRunScenario(options);
  checkWritable(options.out_dir);
  auto lap = Clock::now();
  std::map<std::string, double> phases;
  auto mark = [&](const std::string& phase) {
    const auto now = Clock::now();
    phases[phase] = std::chrono::duration<double>(now - lap).count();
    lap = now;
  };
  const StrokePlan plan = planStrokes(strokeInput(scenario), strokePlanConfig(scenario));
  for (const std::string& note : plan.notes) std::cerr << "note: " << note << "\n";
  mark("plan_strokes");
#ifdef BAXTER_HAVE_ROS
  if (options.backend == "ros") return runOnRos(options, scenario, plan, phases, wall_start);
#endif

  MujocoTwin twin(scenario.twin);
  mark("build_twin");
  const RobotModel& model = twin.scene().robot();
  std::unique_ptr<DrawingController> controller =
      makeController(scenario.controller, model.armChain("base", "right_pen_tip"));
  DrawingSession session(twin, model, sessionConfig(scenario, twin.scene().poses()), &twin);
  ProgressLine progress(options.quiet);
  const SessionResult result = session.run(plan.trajectory, *controller, std::ref(progress));
  mark("session");

  RunContext context;
  context.scenario = &scenario;
  context.effective_scenario = effectiveScenarioText(scenario);
  context.strokes_svg = strokesSvg(plan.strokes, scenario.twin.scene.sheet);
  context.versions = libraryVersions();
  context.have_truth = true;
  context.true_rMo = twin.trueSheetPose();
  context.wall_time_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  RunOutcome outcome;
  outcome.metrics = drawingMetrics(result, context);
  outcome.violations = boundViolations(outcome.metrics, scenario);
  outcome.metrics["backend"] = twin.description();
  for (const auto& [phase, seconds] : phases) outcome.metrics["wall_time_breakdown_s"][phase] = seconds;
  writeRunOutputs(options.out_dir, result, outcome.metrics, context);
  return outcome;
}

#ifdef BAXTER_HAVE_ROS
RunOutcome reportFromBag(const std::string& bag_path, const std::string& out_dir) {
  const auto wall_start = Clock::now();
  RecordedSession record = readSessionRecord(bag_path);
  checkWritable(out_dir);
  // The scenario as it was run, from the bag.
  const fs::path scenario_file =
      fs::temp_directory_path() / ("baxter-draw-report-" + std::to_string(getpid()) + ".yaml");
  writeTextFileAtomically(scenario_file.string(), record.scenario_yaml);
  Scenario scenario;
  try {
    scenario = loadScenario(scenario_file.string());
  } catch (const std::exception& e) {
    fs::remove(scenario_file);
    throw std::runtime_error(bag_path + ": the recorded scenario does not load: " + e.what());
  }
  fs::remove(scenario_file);
  scenario.file = bag_path;
  const JointPoses poses = JointPoses::load(defaultPosesPath());
  DrawingSession::evaluate(record.result, record.trajectory, sessionConfig(scenario, poses));
  RunContext context;
  context.scenario = &scenario;
  context.effective_scenario = record.scenario_yaml;
  context.versions = libraryVersions();
  context.wall_time_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  RunOutcome outcome;
  outcome.metrics = drawingMetrics(record.result, context);
  outcome.metrics["real_time_factor"] = 1.0;  // a recording of a real-time run
  outcome.metrics["wall_time_s"] = record.result.session_time_s;
  outcome.metrics["report_from"] = bag_path;
  nlohmann::json counts;
  for (const auto& [topic, count] : record.topic_counts) counts[topic] = count;
  outcome.metrics["recorded_messages"] = counts;
  outcome.violations = boundViolations(outcome.metrics, scenario);
  writeRunOutputs(out_dir, record.result, outcome.metrics, context);
  return outcome;
}
#else
RunOutcome reportFromBag(const std::string& bag_path, const std::string&) {
  throw std::runtime_error(
      bag_path +
      ": this build has no ROS backend, and bags need it (roscpp and rosbag were not found when "
      "it was configured; tools/install-dependencies.sh installs them, then rebuild)");
}
#endif

}  // namespace baxter

namespace baxter {

namespace {

struct ThesisValue {
  const char* drawing;
  const char* controller;
  const char* planned;  // mean ± std as printed, "" when not published
  const char* drawn;
};

// The thesis's Tables 4 and 5 and section 9's figures (match values, lower
// is better).
const ThesisValue kThesis[] = {
    {"rectangle_fast", "velocity", "8.98 ± 9.63", "4.46 ± 0.97"},
    {"rectangle_slow", "velocity", "19.53 ± 19.37", "52.72 ± 68.69"},
    {"circle_fast", "velocity", "24.03 ± 21.27", "47.71 ± 42.24"},
    {"circle_slow", "velocity", "0.98 ± 0.56", "16.19 ± 7.30"},
    {"rectangle_fast", "torque", "56.88 ± 72.62", "15.13 ± 25.61"},
    {"rectangle_slow", "torque", "21.50 ± 12.33", "2.64 ± 3.84"},
    {"circle_fast", "torque", "1.98 ± 1.50", "2.33 ± 2.07"},
    {"circle_slow", "torque", "21.70 ± 21.58", "15.61 ± 22.6"},
    {"smiley", "velocity", "", "15.50"},
    {"smiley", "torque", "", "5.49"},
    {"board", "torque", "", "2.94 ± 2.87"},
    {"cross", "torque", "", "4.52 ± 5.08"},
    {"circle_mark", "torque", "", "2.89 ± 1.18"},
};

struct Job {
  std::string scenario;
  std::string name;
  int run = 0;
  std::string out;
  pid_t pid = -1;
  int status = -1;
};

struct Statistic {
  std::vector<double> values;
  void add(double v) {
    if (std::isfinite(v)) values.push_back(v);
  }
  double mean() const {
    double s = 0;
    for (double v : values) s += v;
    return values.empty() ? std::nan("") : s / values.size();
  }
  double stddev() const {
    if (values.size() < 2) return 0.0;
    const double m = mean();
    double s = 0;
    for (double v : values) s += (v - m) * (v - m);
    return std::sqrt(s / (values.size() - 1));
  }
  std::string text(int precision = 2) const {
    if (values.empty()) return "n/a";
    std::ostringstream out;
    out.setf(std::ios::fixed);
    out.precision(precision);
    out << mean() << " ± " << stddev();
    return out.str();
  }
};

}  // namespace

int compareScenarios(const std::vector<std::string>& scenarios, int runs, int jobs,
                     const std::string& out_dir, const std::string& program) {
  std::error_code error;
  fs::create_directories(fs::path(out_dir) / "runs", error);
  if (error)
    throw std::runtime_error(out_dir + ": cannot create the comparison folder (" + error.message() + ")");
  std::vector<Job> queue;
  std::map<std::string, std::string> controller_of;
  std::vector<std::string> names;
  for (const std::string& path : scenarios) {
    const Scenario s = loadScenario(path);  // every file checked before any run
    if (controller_of.count(s.name)) throw std::runtime_error(path + ": a second scenario named " + s.name);
    controller_of[s.name] = controllerTypeName(s.controller.type);
    names.push_back(s.name);
    for (int r = 0; r < runs; ++r) {
      Job job;
      job.scenario = path;
      job.name = s.name;
      job.run = r;
      job.out = (fs::path(out_dir) / "runs" / s.name / ("run" + std::to_string(r + 1))).string();
      queue.push_back(job);
    }
  }
  const auto start = std::chrono::steady_clock::now();
  size_t next = 0, done = 0, failed = 0;
  std::vector<Job*> running;
  while (done < queue.size()) {
    while (next < queue.size() && static_cast<int>(running.size()) < jobs) {
      Job& job = queue[next++];
      const int seed = static_cast<int>(loadScenario(job.scenario).twin.seed) + job.run;
      job.pid = fork();
      if (job.pid == 0) {
        const std::string seed_text = std::to_string(seed);
        const std::string log = job.out + ".log";
        fs::create_directories(fs::path(job.out).parent_path());
        if (FILE* f = std::freopen(log.c_str(), "w", stderr)) (void)f;
        if (FILE* f = std::freopen("/dev/null", "w", stdout)) (void)f;
        execl(program.c_str(), program.c_str(), "run", job.scenario.c_str(), "--out", job.out.c_str(),
              "--seed", seed_text.c_str(), "--quiet", static_cast<char*>(nullptr));
        _exit(127);
      }
      if (job.pid < 0) throw std::runtime_error("cannot start a run: fork failed");
      running.push_back(&job);
    }
    int status = 0;
    const pid_t finished = wait(&status);
    for (size_t i = 0; i < running.size(); ++i) {
      if (running[i]->pid != finished) continue;
      running[i]->status = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
      if (running[i]->status != 0 && running[i]->status != 2) ++failed;
      running.erase(running.begin() + i);
      ++done;
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::fprintf(stderr, "  compare: %zu of %zu runs done (%zu failed), %.0f s\n", done, queue.size(),
                   failed, seconds);
      break;
    }
  }

  // Aggregate.
  const char* metrics_names[] = {
      "match_expected_planned", "match_expected_drawn",       "chamfer_mm",      "coverage",
      "spurious_ink",           "pen_force_in_band_fraction", "max_pen_force_n", "drawing_time_s"};
  std::map<std::string, std::map<std::string, Statistic>> stats;
  for (const Job& job : queue) {
    std::ifstream in(fs::path(job.out) / "metrics.json");
    if (!in) continue;
    nlohmann::json m;
    in >> m;
    for (const char* key : metrics_names) {
      if (m.contains(key) && m[key].is_number()) stats[job.name][key].add(m[key].get<double>());
    }
  }
  auto drawingOf = [&](const std::string& name) {
    const std::string controller = controller_of[name];
    const std::string suffix = "_" + controller;
    return name.size() > suffix.size() &&
                   name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0
               ? name.substr(0, name.size() - suffix.size())
               : name;
  };
  std::ostringstream md, csv;
  md << "# Controller comparison\n\n"
     << runs << " run(s) per scenario, seeds from each scenario's own. Match values "
     << "(matchShapes I1, lower is better) as the thesis's Tables 4 and 5, mean ± std; the thesis's "
        "published "
        "values beside them.\n\n";
  md << "| drawing | controller | exp/planned | thesis exp/planned | exp/drawn | thesis exp/drawn | chamfer "
        "mm | "
        "coverage | spurious | force in band |\n|---|---|---|---|---|---|---|---|---|---|\n";
  csv << "scenario,drawing,controller,runs";
  for (const char* key : metrics_names) csv << "," << key << "_mean," << key << "_std";
  csv << "\n";
  for (const std::string& name : names) {
    const std::string drawing = drawingOf(name), controller = controller_of[name];
    std::string thesis_planned = "", thesis_drawn = "";
    for (const ThesisValue& t : kThesis) {
      if (drawing == t.drawing && controller == t.controller) {
        thesis_planned = t.planned;
        thesis_drawn = t.drawn;
      }
    }
    auto& s = stats[name];
    md << "| " << drawing << " | " << controller << " | " << s["match_expected_planned"].text() << " | "
       << thesis_planned << " | " << s["match_expected_drawn"].text() << " | " << thesis_drawn << " | "
       << s["chamfer_mm"].text() << " | " << s["coverage"].text(3) << " | " << s["spurious_ink"].text(3)
       << " | " << s["pen_force_in_band_fraction"].text(3) << " |\n";
    csv << name << "," << drawing << "," << controller << "," << s["chamfer_mm"].values.size();
    for (const char* key : metrics_names) csv << "," << s[key].mean() << "," << s[key].stddev();
    csv << "\n";
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  md << "\n"
     << queue.size() << " runs with " << jobs << " jobs in " << seconds << " s; " << failed
     << " failed (their logs: runs/NAME/runN.log).\n";
  std::ostringstream html;
  html << "<!DOCTYPE html><html><head><meta charset='utf-8'><title>Controller comparison</title><style>"
          "body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}td,th{border:1px solid #ccc;"
          "padding:4px;vertical-align:top}img{width:260px}</style></head><body><h1>Controller comparison</h1>"
          "<p>Drawn pictures (front view, thresholded) of each run; see compare.md for the "
          "numbers.</p><table>";
  for (const std::string& name : names) {
    html << "<tr><th>" << name << "</th>";
    for (int r = 0; r < runs; ++r) {
      const std::string run = "runs/" + name + "/run" + std::to_string(r + 1);
      html << "<td><a href='" << run << "/report.html'><img src='" << run << "/drawn.png'></a><br>run "
           << r + 1 << "</td>";
    }
    html << "</tr>";
  }
  html << "</table></body></html>\n";
  writeTextFileAtomically((fs::path(out_dir) / "compare.md").string(), md.str());
  writeTextFileAtomically((fs::path(out_dir) / "compare.csv").string(), csv.str());
  writeTextFileAtomically((fs::path(out_dir) / "compare.html").string(), html.str());
  std::cout << md.str();
  return failed == 0 ? 0 : 1;
}

}  // namespace baxter
