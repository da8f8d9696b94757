#include "draw_run.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "backends.h"
#include "io/child_process.h"
#include "io/interrupt.h"
#include "io/result_folder.h"
#include "io/text_file.h"
#include "model/model_files.h"
#include "report/drawing_report.h"
#include "report/metric_table.h"
#include "session/drawing_run.h"

namespace baxter {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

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
  return session.completed ? ResultState::kComplete : ResultState::kStopped;
}

// The figures of the whole process up to now, in the metrics.
void stampWallTime(nlohmann::json& metrics, double wall_time_s) {
  metrics["wall_time_s"] = wall_time_s;
  const double sim = metrics.value("sim_time_s", 0.0);
  metrics["real_time_factor"] = wall_time_s > 0 ? sim / wall_time_s : 0.0;
}

}  // namespace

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
  // The folder is checked before any work, so that nothing is lost.
  const std::string target = checkResultTarget(options.out_dir);
  std::map<std::string, double> phases;
  auto lap = Clock::now();
  auto mark = [&](const std::string& phase) {
    phases[phase] = secondsSince(lap);
    lap = Clock::now();
  };
  StrokePlan plan = planScenario(scenario);
  for (const std::string& note : plan.notes) std::cerr << "note: " << note << "\n";
  mark("plan_strokes");

  BackendOptions backend_options;
  backend_options.twin = scenario.twin;
  backend_options.control_period = scenario.twin.control_period;
  backend_options.master_uri = options.master_uri;
  backend_options.dry_run = options.dry_run;
  backend_options.yes = options.yes;
  backend_options.quiet = options.quiet;
  backend_options.motion_plan = "draw '" + scenario.name + "' with the right arm";
  if (options.backend == "ros") {
    const fs::path out(target);
    backend_options.bag_path = ((out.has_parent_path() ? out.parent_path() : fs::path(".")) /
                                (out.filename().string() + ".recording-" + std::to_string(getpid()) + ".bag"))
                                   .string();
  }
  RunOutcome outcome;
  std::map<std::string, std::string> files;
  DrawingRunResult run;
  try {
    std::unique_ptr<OpenedBackend> backend = openBackend(options.backend, backend_options);
    mark(options.backend == "ros" ? "connect" : "build_twin");
    ProgressLine progress(options.quiet);
    DrawingRunSetup setup;
    setup.robot = &backend->robot();
    setup.model = &backend->model();
    setup.poses = &backend->poses();
    setup.truth = backend->truth();
    setup.progress = std::ref(progress);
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
  const bool passed = run.passed();
  outcome.metrics = std::move(run.metrics);
  outcome.violations = std::move(run.violations);
  if (run.session.interrupted_by) outcome.metrics["interrupt_signal"] = run.session.interrupted_by;
  for (const auto& [phase, seconds] : phases) outcome.metrics["wall_time_breakdown_s"][phase] = seconds;
  outcome.metrics["passed"] = passed;
  if (!outcome.violations.empty()) outcome.metrics["bounds_missed"] = outcome.violations;
  run.context.versions = libraryVersions();
  run.context.extra_files = files;
  outcome.metrics["versions"] = run.context.versions;
  ResultFolder folder(target);
  stampWallTime(outcome.metrics, secondsSince(wall_start));
  writeRunOutputs(folder.path(), run.session, outcome.metrics, run.context);
  folder.finish(resultState(run.session));
  outcome.out_dir = target;
  return outcome;
}

RunOutcome reportFromBag(const std::string& bag_path, const std::string& out_dir) {
  const auto wall_start = Clock::now();
  const std::string target = checkResultTarget(out_dir);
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
  DrawingSession::evaluate(record.result, record.trajectory, sessionConfig(scenario, poses));
  RunContext context;
  context.scenario = &scenario;
  context.effective_scenario = record.scenario_yaml;
  context.versions = libraryVersions();
  RunOutcome outcome;
  outcome.metrics = drawingMetrics(record.result, context);
  outcome.metrics["real_time_factor"] = 1.0;  // a recording of a real-time run
  outcome.metrics["report_from"] = bag_path;
  nlohmann::json counts;
  for (const auto& [topic, count] : record.topic_counts) counts[topic] = count;
  outcome.metrics["recorded_messages"] = counts;
  outcome.violations = boundViolations(outcome.metrics, scenario);
  outcome.metrics["passed"] = record.result.completed && outcome.violations.empty();
  if (!outcome.violations.empty()) outcome.metrics["bounds_missed"] = outcome.violations;
  outcome.metrics["report_wall_time_s"] = secondsSince(wall_start);
  outcome.metrics["wall_time_s"] = record.result.session_time_s;
  ResultFolder folder(target);
  writeRunOutputs(folder.path(), record.result, outcome.metrics, context);
  folder.finish(resultState(record.result));
  outcome.out_dir = target;
  return outcome;
}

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
  std::string name;    // the scenario's name
  std::string folder;  // its safe folder name under runs/
  int run = 0;
  int seed = 0;
  std::string out;
  pid_t pid = -1;
  ChildExit exit;
  bool done = false;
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

// What a run's exit status says, for the tables.
std::string jobStatus(const Job& job) {
  if (!job.done) return "not run";
  if (!job.exit.started) return "could not start";
  if (job.exit.signal) return "killed by signal " + std::to_string(job.exit.signal);
  switch (job.exit.exit_code) {
    case exit_status::kPassed:
      return "passed";
    case exit_status::kDrawingFailed:
      return "bounds missed";
    case 130:
    case 143:
      return "interrupted";
    default:
      return "error (exit status " + std::to_string(job.exit.exit_code) + ")";
  }
}

}  // namespace

int compareScenarios(const std::vector<std::string>& scenarios, int runs, int jobs,
                     const std::string& out_dir, const std::string& program) {
  std::vector<Job> queue;
  std::map<std::string, std::string> controller_of, folder_of;
  std::vector<std::string> names;
  for (const std::string& path : scenarios) {
    const Scenario s = loadScenario(path);  // every file checked before any run
    if (controller_of.count(s.name)) throw std::runtime_error(path + ": a second scenario named " + s.name);
    const std::string folder = safePathComponent(s.name);
    for (const auto& [other, other_folder] : folder_of) {
      if (other_folder == folder)
        throw std::runtime_error(path + ": its name '" + s.name + "' and '" + other +
                                 "' would share the folder runs/" + folder);
    }
    controller_of[s.name] = controllerTypeName(s.controller.type);
    folder_of[s.name] = folder;
    names.push_back(s.name);
    for (int r = 0; r < runs; ++r) {
      Job job;
      job.scenario = path;
      job.name = s.name;
      job.folder = folder;
      job.run = r;
      job.seed = static_cast<int>(s.twin.seed) + r;
      queue.push_back(job);
    }
  }
  ResultFolder result(out_dir);  // refuses what is not ours before any run
  const fs::path root(result.path());
  for (Job& job : queue) {
    fs::create_directories(root / "runs" / job.folder);
    job.out = (root / "runs" / job.folder / ("run" + std::to_string(job.run + 1))).string();
  }
  const auto start = Clock::now();
  size_t next = 0, finished = 0;
  std::vector<Job*> running;
  auto reap = [&](pid_t pid, int status) {
    for (size_t i = 0; i < running.size(); ++i) {
      if (running[i]->pid != pid) continue;
      Job& job = *running[i];
      job.exit.started = true;
      if (WIFEXITED(status)) job.exit.exit_code = WEXITSTATUS(status);
      if (WIFSIGNALED(status)) job.exit.signal = WTERMSIG(status);
      job.done = true;
      running.erase(running.begin() + static_cast<long>(i));
      ++finished;
      std::fprintf(stderr, "  compare: %zu of %zu runs done (%s run %d: %s), %.0f s\n", finished,
                   queue.size(), job.name.c_str(), job.run + 1, jobStatus(job).c_str(), secondsSince(start));
      return;
    }
  };
  bool passed_on = false;
  for (;;) {
    while (!interruptRequested() && next < queue.size() && static_cast<int>(running.size()) < jobs) {
      Job& job = queue[next++];
      ChildSpec spec;
      spec.argv = {program,  "run", job.scenario, "--out", job.out, "--seed", std::to_string(job.seed),
                   "--quiet"};
      spec.stdout_path = "/dev/null";
      spec.stderr_path = job.out + ".log";
      spec.own_process_group = true;  // a stop reaches each run once, from here
      spec.handles_interrupts = true;
      job.pid = startChild(spec);
      if (job.pid < 0) {
        job.done = true;
        ++finished;
        continue;
      }
      running.push_back(&job);
    }
    if (running.empty()) break;
    if (interruptRequested() && !passed_on) {
      // Every run stops too, and says so in its own folder.
      for (Job* job : running) kill(job->pid, interruptSignal());
      passed_on = true;
    }
    // Polled, so that a stop request between the check above and the wait
    // is passed on within a tick, not after a whole run.
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid > 0)
      reap(pid, status);
    else
      usleep(20000);
  }

  // Aggregate the runs that finished their drawing (passed or bounds missed).
  const std::vector<const MetricInfo*> compared = comparedMetrics();
  std::map<std::string, std::map<std::string, Statistic>> stats;
  std::vector<const Job*> failed, missed;
  for (const Job& job : queue) {
    const bool drew =
        job.done && job.exit.started && job.exit.signal == 0 &&
        (job.exit.exit_code == exit_status::kPassed || job.exit.exit_code == exit_status::kDrawingFailed);
    if (!drew) {
      failed.push_back(&job);
      continue;
    }
    if (job.exit.exit_code == exit_status::kDrawingFailed) missed.push_back(&job);
    std::ifstream in(fs::path(job.out) / "metrics.json");
    nlohmann::json m;
    try {
      in >> m;
    } catch (const std::exception&) {
      failed.push_back(&job);
      continue;
    }
    for (const MetricInfo* metric : compared) {
      const char* key = metric->name;
      if (m.contains(key) && m[key].is_number()) stats[job.name][key].add(m[key].get<double>());
    }
  }
  auto drawingOf = [&](const std::string& name) {
    const std::string suffix = "_" + controller_of[name];
    return name.size() > suffix.size() &&
                   name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0
               ? name.substr(0, name.size() - suffix.size())
               : name;
  };
  std::ostringstream md, csv;
  md << "# Controller comparison\n\n"
     << runs << " run(s) per scenario, seeds from each scenario's own. Match values "
     << "(matchShapes I1, lower is better) as the thesis's Tables 4 and 5, mean ± std; the thesis's "
        "published values beside them.\n\n";
  // The thesis's published match values stand beside the twin's.
  auto thesisColumn = [](const MetricInfo& metric) -> const char* {
    const std::string name = metric.name;
    return name == "match_expected_planned" ? "thesis exp/planned"
           : name == "match_expected_drawn" ? "thesis exp/drawn"
                                            : nullptr;
  };
  std::string header = "| drawing | controller |", rule = "|---|---|";
  for (const MetricInfo* metric : compared) {
    if (!*metric->compare_heading) continue;
    header += std::string(" ") + metric->compare_heading + " |";
    rule += "---|";
    if (const char* thesis = thesisColumn(*metric)) {
      header += std::string(" ") + thesis + " |";
      rule += "---|";
    }
  }
  md << header << "\n" << rule << "\n";
  csv << "scenario,drawing,controller,runs";
  for (const MetricInfo* metric : compared) csv << "," << metric->name << "_mean," << metric->name << "_std";
  csv << "\n";
  auto csvField = [](const std::string& text) {
    if (text.find_first_of(",\"\n") == std::string::npos) return text;
    std::string quoted = "\"";
    for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
  };
  auto mdField = [](const std::string& text) {
    std::string out;
    for (char c : text)
      out += c == '|' ? std::string("\\|") : c == '\n' ? std::string(" ") : std::string(1, c);
    return out;
  };
  for (const std::string& name : names) {
    const std::string drawing = drawingOf(name), controller = controller_of[name];
    std::string thesis_planned, thesis_drawn;
    for (const ThesisValue& t : kThesis) {
      if (drawing == t.drawing && controller == t.controller) {
        thesis_planned = t.planned;
        thesis_drawn = t.drawn;
      }
    }
    auto& s = stats[name];
    md << "| " << mdField(drawing) << " | " << controller << " |";
    for (const MetricInfo* metric : compared) {
      if (!*metric->compare_heading) continue;
      md << " " << s[metric->name].text(metric->compare_precision) << " |";
      if (thesisColumn(*metric))
        md << " " << (std::string(metric->name) == "match_expected_planned" ? thesis_planned : thesis_drawn)
           << " |";
    }
    md << "\n";
    csv << csvField(name) << "," << csvField(drawing) << "," << controller << ","
        << s["chamfer_mm"].values.size();
    for (const MetricInfo* metric : compared)
      csv << "," << s[metric->name].mean() << "," << s[metric->name].stddev();
    csv << "\n";
  }
  const double seconds = secondsSince(start);
  md << "\n"
     << queue.size() << " runs with " << jobs << " jobs in " << fixed(seconds, 0) << " s; " << failed.size()
     << " failed, " << missed.size() << " missed their bounds.\n";
  for (const Job* job : failed) {
    md << "- failed: " << mdField(job->name) << " run " << job->run + 1 << " (seed " << job->seed
       << "): " << jobStatus(*job) << "; its log: runs/" << job->folder << "/run" << job->run + 1 << ".log\n";
  }
  for (const Job* job : missed) {
    md << "- bounds missed: " << mdField(job->name) << " run " << job->run + 1 << " (seed " << job->seed
       << "): runs/" << job->folder << "/run" << job->run + 1 << "/metrics.json\n";
  }
  std::ostringstream html;
  html << "<!DOCTYPE html><html><head><meta charset='utf-8'><title>Controller comparison</title><style>"
          "body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}td,th{border:1px solid #ccc;"
          "padding:4px;vertical-align:top}img{width:260px}.bad{color:#b00}</style></head><body>"
          "<h1>Controller comparison</h1><p>Drawn pictures (front view, thresholded) of each run; see "
          "compare.md for the numbers.</p><table>";
  for (const std::string& name : names) {
    html << "<tr><th>" << htmlEscape(name) << "</th>";
    for (const Job& job : queue) {
      if (job.name != name) continue;
      const std::string run = "runs/" + job.folder + "/run" + std::to_string(job.run + 1);
      const std::string status = jobStatus(job);
      html << "<td><a href='" << htmlEscape(run) << "/report.html'><img src='" << htmlEscape(run)
           << "/drawn.png' alt='no picture'></a><br>run " << job.run + 1 << ": "
           << (status == "passed" ? "" : "<span class='bad'>") << htmlEscape(status)
           << (status == "passed" ? "" : "</span>") << "</td>";
    }
    html << "</tr>";
  }
  html << "</table></body></html>\n";
  writeTextFileAtomically((root / "compare.md").string(), md.str());
  writeTextFileAtomically((root / "compare.csv").string(), csv.str());
  writeTextFileAtomically((root / "compare.html").string(), html.str());
  const int signal_number = interruptSignal();
  result.finish(signal_number ? ResultState::kInterrupted : ResultState::kComplete);
  std::cout << md.str();
  if (signal_number) return interruptExitStatus(signal_number);
  if (!failed.empty()) return exit_status::kError;
  return missed.empty() ? exit_status::kPassed : exit_status::kDrawingFailed;
}

}  // namespace baxter
