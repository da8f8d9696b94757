#include "draw_sweep.h"

#include <fcntl.h>
#include <sys/file.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "compare_pool.h"
#include "draw_run.h"
#include "io/child_process.h"
#include "io/interrupt.h"
#include "io/result_folder.h"
#include "io/text_file.h"
#include "scenario/scenario.h"
#include "session/drawing_run.h"
#include "sweep/sweep_plan.h"
#include "sweep/sweep_results.h"

namespace baxter {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

std::string hostName() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

// A word for a POSIX shell, quoted so that it stays one word whatever it
// holds (the job script and --print-only's lines).
std::string shellWord(const std::string& word) {
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// The sweep's folder: made, or one a sweep made before (resumed). Any other
// existing path is refused before any work.
fs::path prepareSweepFolder(const std::string& out_dir) {
  std::error_code error;
  const fs::path dir = fs::absolute(out_dir, error).lexically_normal();
  if (out_dir.empty() || dir == fs::path("/") || dir.filename() == "." || dir.filename() == "..")
    throw std::runtime_error("--out '" + out_dir + "': give a folder for the sweep's results");
  if (fs::exists(dir, error)) {
    if (!fs::is_directory(dir, error))
      throw std::runtime_error(dir.string() + ": exists and is not a folder");
    const bool ours = fs::exists(dir / "sweep.json", error) && fs::exists(dir / kResultMarker, error);
    if (!ours && !fs::is_empty(dir, error))
      throw std::runtime_error(dir.string() +
                               ": exists and is not a sweep's folder (no sweep.json); give another --out");
  }
  fs::create_directories(dir / "runs", error);
  if (error) throw std::runtime_error(dir.string() + ": cannot make it (" + error.message() + ")");
  std::ofstream marker(dir / kResultMarker, std::ios::trunc);
  marker << "sweep\n";
  if (!marker) throw std::runtime_error((dir / kResultMarker).string() + ": cannot write it");
  return dir;
}

// Held while a sweep writes its folder: a second sweep on the same folder
// is refused (its plan would change under the first one's runs). The lock
// dies with its process.
class SweepLock {
 public:
  explicit SweepLock(const fs::path& dir) {
    const std::string path = (dir / ".sweep.lock").string();
    fd_ = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw std::runtime_error(path + ": cannot open it (" + std::strerror(errno) + ")");
    if (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      close(fd_);
      throw std::runtime_error(dir.string() + ": another sweep is running in this folder");
    }
  }
  ~SweepLock() { close(fd_); }
  SweepLock(const SweepLock&) = delete;
  SweepLock& operator=(const SweepLock&) = delete;

 private:
  int fd_ = -1;
};

std::vector<std::string> taskArgv(const std::string& program, const fs::path& dir, int index) {
  return {program, "sweep-task", dir.string(), std::to_string(index)};
}

// "0-3,5,7-9" of sorted indices.
std::string arrayRanges(const std::vector<int>& indices) {
  std::string out;
  for (size_t i = 0; i < indices.size();) {
    size_t j = i;
    while (j + 1 < indices.size() && indices[j + 1] == indices[j] + 1) ++j;
    out += (out.empty() ? "" : ",") + std::to_string(indices[i]);
    if (j > i) out += "-" + std::to_string(indices[j]);
    i = j + 1;
  }
  return out;
}

// Runs a program and returns its standard output; throws with its output
// when it fails.
std::string captureOutput(const std::vector<std::string>& argv, const fs::path& scratch) {
  ChildSpec spec;
  spec.argv = argv;
  spec.stdout_path = (scratch / ("output-" + std::to_string(getpid()) + ".txt")).string();
  spec.stderr_path = "=stdout";
  const ChildExit exit = runChild(spec);
  std::ifstream in(spec.stdout_path);
  const std::string output((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::error_code error;
  fs::remove(spec.stdout_path, error);
  if (!exit.started) throw std::runtime_error(argv[0] + ": not found (is Slurm installed and on PATH?)");
  if (!exit.succeeded()) {
    std::string shown = output.substr(0, 2000);
    while (!shown.empty() && shown.back() == '\n') shown.pop_back();
    throw std::runtime_error(argv[0] + " failed (" + exit.describe() + "): " + shown);
  }
  return output;
}

// The job ids a sweep submitted (slurm/jobs.txt, a line each: the id and
// when it was submitted).
std::vector<std::string> submittedJobs(const fs::path& dir) {
  std::vector<std::string> jobs;
  std::ifstream in(dir / "slurm" / "jobs.txt");
  for (std::string line; std::getline(in, line);) {
    const std::string id = line.substr(0, line.find(' '));
    if (!id.empty()) jobs.push_back(id);
  }
  return jobs;
}

// How many of the jobs' tasks Slurm still holds (pending or running, and,
// with `completing`, those whose processes are still being ended); -1 when
// squeue cannot say.
int queuedTasks(const std::vector<std::string>& jobs, const fs::path& scratch, bool completing) {
  if (jobs.empty()) return 0;
  std::string list;
  for (const std::string& job : jobs) list += (list.empty() ? "" : ",") + job;
  try {
    // One line per task (-r): its id and state; finished jobs are gone. A
    // task in COMPLETING (CG) has ended and its processes are being ended:
    // it will not run again, so a sweep called again just after a killed
    // task need not wait for it; one waiting for results does (it may
    // still be writing its file).
    const std::string out = captureOutput({"squeue", "-h", "-r", "-o", "%i %t", "-j", list}, scratch);
    int count = 0;
    std::istringstream lines(out);
    for (std::string line; std::getline(lines, line);) {
      std::istringstream fields(line);
      std::string id, state;
      fields >> id >> state;
      count += !id.empty() && (completing || state != "CG");
    }
    return count;
  } catch (const std::exception& e) {
    // squeue refuses ids it has forgotten (finished a while ago): none queued.
    if (std::string(e.what()).find("Invalid job id") != std::string::npos) return 0;
    return -1;
  }
}

// Submits the wanted runs as job arrays of at most 1000 tasks each (Slurm's
// default MaxArraySize is 1001); returns the job ids.
std::vector<std::string> submitSlurm(const SweepOptions& o, const SweepPlan& plan, const fs::path& dir,
                                     const std::vector<int>& wanted, const std::string& program) {
  const fs::path slurm = dir / "slurm";
  std::error_code error;
  fs::create_directories(slurm, error);
  if (error) throw std::runtime_error(slurm.string() + ": cannot make it (" + error.message() + ")");
  std::vector<std::string> ids;
  constexpr int kBlock = 1000;
  std::map<int, std::vector<int>> blocks;  // offset -> array ids
  for (int index : wanted) blocks[index / kBlock * kBlock].push_back(index % kBlock);
  for (const auto& [offset, tasks] : blocks) {
    const fs::path script = slurm / ("array-" + std::to_string(offset) + ".sh");
    writeTextFileAtomically(script.string(),
                            "#!/bin/sh\n# Runs of the sweep " + plan.name + ", one per array task: run " +
                                std::to_string(offset) + " + the task's id.\nexec " + shellWord(program) +
                                " sweep-task " + shellWord(dir.string()) + " \"$((SLURM_ARRAY_TASK_ID + " +
                                std::to_string(offset) + "))\"\n");
    fs::permissions(script, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec, error);
    std::vector<std::string> argv = {
        "sbatch",
        "--parsable",
        "--job-name=sweep-" + safePathComponent(plan.name),
        "--array=" + arrayRanges(tasks) + (o.max_parallel > 0 ? "%" + std::to_string(o.max_parallel) : ""),
        "--output=" + (slurm / ("task-" + std::to_string(offset) + "-%a.log")).string(),
        "--chdir=" + dir.string(),
        "--ntasks=1",
        "--cpus-per-task=1"};
    if (!o.partition.empty()) argv.push_back("--partition=" + o.partition);
    if (!o.time.empty()) argv.push_back("--time=" + o.time);
    if (!o.memory.empty()) argv.push_back("--mem=" + o.memory);
    for (const std::string& extra : o.sbatch_args) argv.push_back(extra);
    argv.push_back(script.string());
    timespec submitted{};
    clock_gettime(CLOCK_REALTIME, &submitted);
    std::string id = captureOutput(argv, slurm);
    id = id.substr(0, id.find_first_of(";\n"));
    if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
      throw std::runtime_error("sbatch gave no job id (it said: " + id + ")");
    ids.push_back(id);
    // The id and when sbatch was called (seconds since 1970).
    std::ofstream jobs(slurm / "jobs.txt", std::ios::app);
    char when[48];
    std::snprintf(when, sizeof when, "%.3f",
                  static_cast<double>(submitted.tv_sec) + submitted.tv_nsec * 1e-9);
    jobs << id << " " << when << "\n";
    std::fprintf(stderr, "  sweep: submitted job %s, %zu tasks (runs %s, + %d)\n", id.c_str(), tasks.size(),
                 arrayRanges(tasks).c_str(), offset);
  }
  return ids;
}

// Run index's result, when it is of the plan's scenario ("not run" else).
SweepRunResult resultOf(const SweepPlan& plan, const fs::path& dir, int index) {
  return readSweepRunResult(dir.string(), index, plan.runs[static_cast<size_t>(index)].hash);
}

// Records run index as an error with message (a task that ended without
// writing its result), so that the database says why.
void recordRunError(const SweepPlan& plan, const fs::path& dir, int index, const std::string& message) {
  SweepRunResult error;
  error.index = index;
  error.hash = plan.runs[static_cast<size_t>(index)].hash;
  error.status = sweep_status::kError;
  error.message = message;
  error.host = hostName();
  writeSweepRunResult(dir.string(), error);
}

// A run whose task says it was interrupted, when the sweep itself was not
// stopped, was stopped from outside: it is recorded as an error saying so
// (run again only with --retry-failed), not as interrupted (run again).
void recordOutsideStops(const SweepPlan& plan, const fs::path& dir, const std::vector<int>& indices,
                        const std::string& message) {
  for (const int index : indices) {
    SweepRunResult r = resultOf(plan, dir, index);
    if (r.status != sweep_status::kInterrupted) continue;
    r.status = sweep_status::kError;
    r.message = message;
    writeSweepRunResult(dir.string(), r);
  }
}

// Waits until every wanted run has its result or Slurm holds none of the
// jobs' tasks any more; a line of progress whenever the count changes.
void waitForSlurm(const fs::path& dir, const SweepPlan& plan, const std::vector<int>& wanted,
                  const std::vector<std::string>& jobs) {
  const auto start = Clock::now();
  std::set<int> pending(wanted.begin(), wanted.end());
  auto last_queue_check = Clock::now() - std::chrono::seconds(10);
  size_t reported = 0;
  while (!pending.empty() && !interruptRequested()) {
    auto gather = [&] {
      for (auto it = pending.begin(); it != pending.end();)
        it = resultOf(plan, dir, *it).status != sweep_status::kNotRun ? pending.erase(it) : std::next(it);
    };
    gather();
    const size_t done = wanted.size() - pending.size();
    if (done != reported) {
      std::fprintf(stderr, "  sweep: %zu of %zu runs done, %.0f s\n", done, wanted.size(),
                   secondsSince(start));
      reported = done;
    }
    if (pending.empty()) break;
    if (secondsSince(last_queue_check) >= 2.0) {
      last_queue_check = Clock::now();
      if (queuedTasks(jobs, dir / "slurm", /*completing=*/true) == 0) {
        // A last look: a task may have written its file as it left the queue.
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
        gather();
        // A task that left the queue without its file was killed (a time
        // or memory limit, a node lost): an error, as a local task's crash.
        for (const int index : pending)
          recordRunError(plan, dir, index,
                         "the run's Slurm task left the queue without a result (killed; see " +
                             (dir / "slurm").string() + "/task-*-" + std::to_string(index % 1000) + ".log)");
        if (!pending.empty())
          std::fprintf(stderr,
                       "  sweep: the jobs left the queue with %zu runs not done (recorded as errors)\n",
                       pending.size());
        break;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
  }
  if (interruptRequested()) {
    std::fprintf(stderr,
                 "  sweep: stopped waiting; the jobs go on (scancel stops them; sweep-collect gathers)\n");
    return;
  }
  // A task stopped by a signal while the sweep itself was not stopped was
  // stopped by Slurm (scancel, its time limit, preemption): killed, an error.
  recordOutsideStops(
      plan, dir, wanted,
      "the run's Slurm task was stopped by a signal (scancel, its time limit or preemption; see " +
          (dir / "slurm").string() + "/task-*.log)");
}

int exitStatusOf(const SweepCollection& c) {
  bool missed = false, failed = false;
  for (const SweepRunResult& r : c.results) {
    missed = missed || r.status == sweep_status::kFailedBounds;
    failed = failed || r.status == sweep_status::kError || r.status == sweep_status::kNotRun ||
             r.status == sweep_status::kInterrupted;
  }
  if (failed) return exit_status::kError;
  return missed ? exit_status::kDrawingFailed : exit_status::kPassed;
}

// Collects, writes the database and the report, trims; prints where.
SweepCollection collectAndReport(const fs::path& dir, int keep, double budget_mb) {
  const auto start = Clock::now();
  SweepCollection c = collectSweep(dir.string());
  writeSweepDatabase(c, (dir / "results.sqlite").string());
  const std::string note = writeSweepReport(c, dir.string());
  if (!note.empty()) std::cerr << "baxter-draw: " << note << "\n";
  const int trimmed = trimSweepRuns(c, dir.string(), keep, static_cast<std::uintmax_t>(budget_mb * 1e6));
  std::cout << (dir / "sweep.html").string() << ": " << sweepStatusLine(c) << " (results.sqlite";
  if (trimmed > 0) std::cout << "; " << trimmed << " run folders trimmed to the budget";
  std::cout << "; collected in " << std::fixed;
  std::cout.precision(1);
  std::cout << secondsSince(start) << " s)\n";
  std::cout.unsetf(std::ios::fixed);
  return c;
}

}  // namespace

void writeSweepPlanFiles(const SweepPlan& plan, const std::string& sweep_dir) {
  const fs::path dir(sweep_dir);
  writeTextFileAtomically((dir / "sweep.json").string(), sweepPlanJson(plan));
  for (const SweepRun& run : plan.runs) {
    const fs::path folder = sweepRunFolder(dir.string(), run.index);
    const fs::path scenario = folder / "scenario.yaml";
    std::error_code error;
    fs::create_directories(folder, error);
    if (error) throw std::runtime_error(folder.string() + ": cannot make it (" + error.message() + ")");
    std::ifstream in(scenario);
    const std::string existing((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (existing != run.scenario_yaml) writeTextFileAtomically(scenario.string(), run.scenario_yaml);
  }
}

std::vector<CompareJob> runSweepTasksLocally(const SweepPlan& plan, const std::string& sweep_dir,
                                             const std::vector<int>& wanted, int jobs,
                                             const std::string& program, const char* what) {
  const fs::path dir(sweep_dir);
  std::vector<CompareJob> queue;
  for (int index : wanted) {
    const SweepRun& run = plan.runs[static_cast<size_t>(index)];
    CompareJob job;
    job.name = run.base;
    job.index = index;
    job.run = run.draw;
    job.seed = static_cast<int>(run.seed);
    job.relative = fs::relative(sweepRunFolder(dir.string(), index), dir).string();
    job.argv = taskArgv(program, dir, index);
    job.in_process = [dir, index] { return runSweepTask(dir.string(), index); };
    job.log = sweepRunFolder(dir.string(), index) + "/task.log";
    job.out = sweepRunFolder(dir.string(), index) + "/out";
    queue.push_back(job);
  }
  runCompareJobs(queue, jobs, what, [&](const CompareJob& job) {
    const SweepRunResult r = resultOf(plan, dir, job.index);
    const std::string about = "run " + std::to_string(job.index) + ", " + job.name;
    if (r.status != sweep_status::kNotRun) return about + ": " + r.status;
    return about + ": " + jobStatus(job) + ", no result (see " + job.log + ")";
  });
  if (!interruptRequested())
    recordOutsideStops(plan, dir, wanted, "the run's task was stopped by a signal from outside the sweep");
  // A task that died without its file (a crash) is recorded here, so that
  // the database says why.
  for (const CompareJob& job : queue) {
    if (!job.done || interruptRequested() || resultOf(plan, dir, job.index).status != sweep_status::kNotRun)
      continue;
    if (job.exit.signal == 0 && job.exit.started && job.exit.exit_code >= 128) continue;  // interrupted
    recordRunError(plan, dir, job.index,
                   "the run's task ended without a result (" + jobStatus(job) + "; see " + job.log + ")");
  }
  return queue;
}

int runSweep(const SweepOptions& o, const std::string& program) {
  if (o.slurm && o.print_only) throw std::runtime_error("--slurm and --print-only: give one of them");
  const SweepPlan plan = loadSweep(o.sweep_file);  // every run checked before any work
  if (o.print_only && o.out_dir.empty())
    throw std::runtime_error("--print-only needs --out (the tasks' folder)");
  const fs::path dir = prepareSweepFolder(o.out_dir);
  const SweepLock lock(dir);  // one sweep at a time in a folder
  // Tasks of an earlier --slurm call still queued would run twice.
  const std::vector<std::string> earlier_jobs = submittedJobs(dir);
  if (!earlier_jobs.empty()) {
    const int queued = queuedTasks(earlier_jobs, dir / "slurm", /*completing=*/false);
    if (queued > 0) {
      std::string ids;
      for (const std::string& job : earlier_jobs) ids += " " + job;
      throw std::runtime_error(dir.string() + ": " + std::to_string(queued) +
                               " tasks of this sweep are still queued in Slurm (jobs" + ids +
                               "); wait for them (baxter-draw sweep-status) or scancel them first");
    }
  }
  writeSweepPlanFiles(plan, dir.string());
  std::vector<int> wanted;
  int skipped = 0;
  for (const SweepRun& run : plan.runs) {
    if (!sweepRunWanted(resultOf(plan, dir, run.index), run.hash, o.retry_failed)) {
      ++skipped;
      continue;
    }
    wanted.push_back(run.index);
  }
  std::fprintf(stderr, "  sweep %s: %zu runs in %zu groups; %zu to run, %d already done%s\n",
               plan.name.c_str(), plan.runs.size(), plan.groups.size(), wanted.size(), skipped,
               skipped > 0 && !o.retry_failed ? " (--retry-failed runs the failed ones again)" : "");
  if (o.print_only) {
    // One line per task, for any other scheduler; then sweep-collect.
    for (int index : wanted) {
      std::string line;
      for (const std::string& word : taskArgv(program, dir, index))
        line += (line.empty() ? "" : " ") + shellWord(word);
      std::cout << line << "\n";
    }
    return 0;
  }
  if (!wanted.empty() && o.slurm) {
    const std::vector<std::string> jobs = submitSlurm(o, plan, dir, wanted, program);
    if (o.no_wait) {
      std::cout << "submitted " << wanted.size() << " runs as job";
      for (const std::string& job : jobs) std::cout << " " << job;
      std::cout << "; follow with `baxter-draw sweep-status " << dir.string()
                << "`, gather with `baxter-draw "
                << "sweep-collect " << dir.string() << "`\n";
      return 0;
    }
    waitForSlurm(dir, plan, wanted, jobs);
  } else if (!wanted.empty()) {
    runSweepTasksLocally(plan, dir.string(), wanted, o.jobs, program, "sweep");
  }
  const SweepCollection c = collectAndReport(dir, o.keep, o.budget_mb);
  if (interruptRequested()) return interruptExitStatus(interruptSignal());
  return exitStatusOf(c);
}

int runSweepTask(const std::string& sweep_dir, int index) {
  const auto start = Clock::now();
  const fs::path dir = fs::absolute(sweep_dir);
  const nlohmann::json plan =
      nlohmann::json::parse(readTextFile((dir / "sweep.json").string(), "sweep plan"));
  const nlohmann::json& runs = plan.at("runs");
  if (index < 0 || index >= static_cast<int>(runs.size()))
    throw std::runtime_error(dir.string() + ": the sweep has no run " + std::to_string(index) + " (it has " +
                             std::to_string(runs.size()) + ")");
  const std::string folder = sweepRunFolder(dir.string(), index);
  const std::string scenario = folder + "/scenario.yaml";
  SweepRunResult result;
  result.index = index;
  result.hash = runs[static_cast<size_t>(index)].at("hash").get<std::string>();
  result.host = hostName();
  try {
    if (scenarioHash(loadScenario(scenario)) != result.hash)
      throw std::runtime_error(scenario + ": changed since the sweep was planned (run the sweep again)");
    RunOptions options;
    options.scenario_path = scenario;
    options.out_dir = folder + "/out";
    options.quiet = true;
    const RunOutcome outcome = runScenario(options);
    result.metrics = outcome.metrics;
    const int status = outcome.exitStatus();
    if (status == exit_status::kPassed) {
      result.status = sweep_status::kPassed;
    } else if (status == exit_status::kDrawingFailed) {
      result.status = sweep_status::kFailedBounds;
      for (const std::string& v : outcome.violations)
        result.message += (result.message.empty() ? "" : "; ") + v;
      if (result.message.empty()) result.message = outcome.metrics.value("failure", std::string());
    } else if (status == exit_status::kError) {
      result.status = sweep_status::kError;
      result.message =
          outcome.metrics.value("stop_reason", outcome.metrics.value("failure", std::string("stopped")));
    } else {
      result.status = sweep_status::kInterrupted;
    }
  } catch (const std::exception& e) {
    result.status = interruptRequested() ? sweep_status::kInterrupted : sweep_status::kError;
    result.message = e.what();
  }
  // From the process's start: the whole task, as a scheduler runs it.
  result.wall_time_s = secondsSinceProcessStart(start);
  writeSweepRunResult(dir.string(), result);
  std::cerr << "run " << index << ": " << result.status
            << (result.message.empty() ? "" : " (" + result.message + ")") << ", " << result.wall_time_s
            << " s on " << result.host << (isForkedCopy() ? " (in a forked copy of the sweep's process)" : "")
            << "\n";
  if (interruptRequested()) return interruptExitStatus(interruptSignal());
  return 0;
}

int sweepStatus(const std::string& sweep_dir) {
  const fs::path dir = fs::absolute(sweep_dir);
  const SweepCollection c = collectSweep(dir.string());
  std::cout << c.plan.value("name", std::string("sweep")) << ": " << sweepStatusLine(c) << "\n";
  std::map<std::string, std::map<std::string, int>> by_group;
  for (size_t i = 0; i < c.results.size(); ++i) {
    const int group = c.plan["runs"][i].value("group", 0);
    ++by_group[c.plan["groups"][static_cast<size_t>(group)].value("label", std::string())]
              [c.results[i].status];
  }
  for (const auto& [label, counts] : by_group) {
    std::cout << "  " << label << ":";
    for (const auto& [status, count] : counts) std::cout << " " << count << " " << status << ";";
    std::cout << "\n";
  }
  const std::vector<std::string> jobs = submittedJobs(dir);
  if (!jobs.empty()) {
    const int queued = queuedTasks(jobs, dir / "slurm", /*completing=*/false);
    std::cout << "  Slurm: jobs";
    for (const std::string& job : jobs) std::cout << " " << job;
    if (queued < 0)
      std::cout << ", squeue cannot say how many tasks are queued\n";
    else
      std::cout << ", " << queued << " tasks pending or running\n";
  }
  return 0;
}

int sweepCollect(const std::string& sweep_dir, int keep, double budget_mb) {
  const SweepCollection c = collectAndReport(fs::absolute(sweep_dir), keep, budget_mb);
  return exitStatusOf(c);
}

}  // namespace baxter
