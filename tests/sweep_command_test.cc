// baxter-draw sweep as a lab runs it: local runs, a sweep killed half-way
// and resumed, a run that errors among runs that pass, the task list for
// another scheduler, and a real single-node Slurm cluster (started here,
// stopped by process id) whose job array gives the same results as local
// runs. Runs the built program on short drawings.
#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "io/child_process.h"
#include "io/text_file.h"
#include "sweep/sweep_results.h"

namespace baxter {
namespace {

namespace fs = std::filesystem;

const std::string kProgram = std::string(BAXTER_BIN_DIR) + "/baxter-draw";
const std::string kSlurmCluster = std::string(BAXTER_SOURCE_DIR) + "/tests/slurm_cluster.sh";

// A short drawing (a 20 mm circle, about 3 s of wall time).
const char* const kMark =
    "name: mark\n"
    "input: {kind: shape, shape: circle_mark, diameter_mm: 20}\n"
    "controller: {type: impedance}\n"
    "bounds:\n"
    "  truth_coverage: {min: 0.9}\n";

double modificationTime(const fs::path& file) {
  struct stat status {};
  if (stat(file.c_str(), &status) != 0) return 0.0;
  return static_cast<double>(status.st_mtim.tv_sec) + status.st_mtim.tv_nsec * 1e-9;
}

// The figures of a drawing that do not depend on the machine's speed.
nlohmann::json drawingFigures(const nlohmann::json& metrics) {
  nlohmann::json figures = nlohmann::json::object();
  for (auto it = metrics.begin(); it != metrics.end(); ++it) {
    const std::string& key = it.key();
    const bool computer_time = key.find("wall") != std::string::npos || key == "real_time_factor" ||
                               key.find("_us") != std::string::npos;
    if (!it->is_number() || computer_time) continue;
    figures[key] = *it;
  }
  return figures;
}

class SweepCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::path(BAXTER_TEST_OUTPUT_DIR) /
            ("sweep_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    std::ofstream(root_ / "mark.yaml") << kMark;
  }
  ChildExit run(const std::vector<std::string>& args, const std::string& name) {
    ChildSpec spec;
    spec.argv = {kProgram};
    spec.argv.insert(spec.argv.end(), args.begin(), args.end());
    spec.stdout_path = (root_ / (name + ".log")).string();
    spec.stderr_path = "=stdout";
    return runChild(spec);
  }
  std::string log(const std::string& name) { return readTextFile((root_ / (name + ".log")).string(), "log"); }
  fs::path writeSweep(const std::string& name, const std::string& text) {
    const fs::path path = root_ / (name + ".yaml");
    std::ofstream(path) << text;
    return path;
  }
  fs::path root_;
};

TEST_F(SweepCommandTest, LocalRunsAreRecordedAndEachReproducesAlone) {
  const fs::path sweep =
      writeSweep("local",
                 "scenarios: mark.yaml\nseed: 5\ndraws: 2\n"
                 "grid:\n  planning.max_speed: [0.03, 0.05]\n"
                 "random:\n  perturbations.gravity_model_mass_error: {uniform: [0, 0.08]}\n");
  const fs::path out = root_ / "out";
  const ChildExit exit = run({"sweep", sweep.string(), "--out", out.string(), "--jobs", "2"}, "sweep");
  ASSERT_EQ(exit.exit_code, 0) << log("sweep");
  EXPECT_NE(log("sweep").find("4 runs: 4 passed"), std::string::npos) << log("sweep");
  const SweepCollection c = collectSweep(out.string());
  ASSERT_EQ(c.results.size(), 4u);
  for (const SweepRunResult& r : c.results) {
    EXPECT_EQ(r.status, sweep_status::kPassed) << r.index << ": " << r.message;
    EXPECT_GT(r.metrics.value("truth_coverage", 0.0), 0.9);
    EXPECT_FALSE(r.host.empty());
    EXPECT_GT(r.wall_time_s, 0.0);
    // Each run in a forked copy of the sweep's process, which has its
    // libraries loaded already.
    const std::string task_log =
        readTextFile(sweepRunFolder(out.string(), r.index) + "/task.log", "task log");
    EXPECT_NE(task_log.find("in a forked copy of the sweep's process"), std::string::npos) << task_log;
  }
  EXPECT_TRUE(fs::exists(out / "results.sqlite"));
  EXPECT_TRUE(fs::exists(out / "sweep.html"));
  EXPECT_TRUE(fs::exists(out / "sweep_score.png"));
  // Run 3 again alone, from its own scenario file: the same drawing.
  const fs::path alone = root_ / "alone";
  const ChildExit again =
      run({"run", (out / "runs" / "000003" / "scenario.yaml").string(), "--out", alone.string(), "--quiet"},
          "alone");
  ASSERT_EQ(again.exit_code, 0) << log("alone");
  const nlohmann::json metrics =
      nlohmann::json::parse(readTextFile((alone / "metrics.json").string(), "metrics"));
  EXPECT_EQ(drawingFigures(metrics), drawingFigures(c.results[3].metrics));
  EXPECT_GT(drawingFigures(metrics).size(), 20u);
  // A second call finds every run done and runs none.
  const ChildExit second = run({"sweep", sweep.string(), "--out", out.string()}, "second");
  EXPECT_EQ(second.exit_code, 0) << log("second");
  EXPECT_NE(log("second").find("0 to run, 4 already done"), std::string::npos) << log("second");
}

TEST_F(SweepCommandTest, AKilledSweepCompletesOnTheSecondCallWithoutRedoingFinishedRuns) {
  const fs::path sweep = writeSweep("resume", "scenarios: mark.yaml\nseed: 2\ndraws: 4\n");
  const fs::path out = root_ / "out";
  ChildSpec spec;
  spec.argv = {kProgram, "sweep", sweep.string(), "--out", out.string(), "--jobs", "1"};
  spec.stdout_path = (root_ / "first.log").string();
  spec.stderr_path = "=stdout";
  const pid_t pid = startChild(spec);
  ASSERT_GT(pid, 0);
  const fs::path first_result = fs::path(sweepRunFolder(out.string(), 0)) / "result.json";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!fs::exists(first_result) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_TRUE(fs::exists(first_result)) << log("first");
  // A second sweep on the same folder meanwhile is refused.
  const ChildExit meanwhile = run({"sweep", sweep.string(), "--out", out.string()}, "meanwhile");
  EXPECT_EQ(meanwhile.exit_code, 1) << log("meanwhile");
  EXPECT_NE(log("meanwhile").find("another sweep is running in this folder"), std::string::npos)
      << log("meanwhile");
  kill(pid, SIGKILL);  // no chance to pass anything on
  int status = 0;
  waitpid(pid, &status, 0);
  // Its running task learns of its parent's death and stops.
  std::this_thread::sleep_for(std::chrono::seconds(2));
  const SweepCollection half = collectSweep(out.string());
  int done = 0;
  std::map<int, double> finished_at;
  for (const SweepRunResult& r : half.results) {
    if (r.status != sweep_status::kPassed) continue;
    ++done;
    finished_at[r.index] = modificationTime(fs::path(sweepRunFolder(out.string(), r.index)) / "result.json");
  }
  ASSERT_GE(done, 1);
  ASSERT_LT(done, 4) << "the sweep was not killed half-way";
  const ChildExit second = run({"sweep", sweep.string(), "--out", out.string(), "--jobs", "2"}, "second");
  ASSERT_EQ(second.exit_code, 0) << log("second");
  EXPECT_NE(
      log("second").find(std::to_string(4 - done) + " to run, " + std::to_string(done) + " already done"),
      std::string::npos)
      << log("second");
  const SweepCollection whole = collectSweep(out.string());
  for (const SweepRunResult& r : whole.results) EXPECT_EQ(r.status, sweep_status::kPassed) << r.index;
  for (const auto& [index, time] : finished_at) {
    EXPECT_EQ(modificationTime(fs::path(sweepRunFolder(out.string(), index)) / "result.json"), time)
        << "run " << index << " was done again";
  }
}

TEST_F(SweepCommandTest, ARunThatErrorsIsRecordedAndTheSweepGoesOn) {
  // A 300 mm wide rectangle on a sheet 15 cm farther away than usual: the
  // low ones reach, the tall ones do not. At this seed the heights are 17,
  // 55, 82 and 63 mm.
  std::ofstream(root_ / "far.yaml") << "name: far\ninput: {kind: shape, shape: rectangle, width_mm: 300, "
                                       "height_mm: 30}\nplanning: {max_speed: 0.05}\ncontroller: {type: "
                                       "impedance}\nscene:\n  sheet: {centre: [0.77, -0.10, -0.1998]}\n";
  const fs::path sweep = writeSweep(
      "errors", "scenarios: far.yaml\nseed: 3\ndraws: 4\nrandom:\n  input.height_mm: {uniform: [15, 100]}\n");
  const fs::path out = root_ / "out";
  const ChildExit exit = run({"sweep", sweep.string(), "--out", out.string(), "--jobs", "2"}, "sweep");
  EXPECT_EQ(exit.exit_code, 1) << log("sweep");
  const SweepCollection c = collectSweep(out.string());
  ASSERT_EQ(c.results.size(), 4u);
  int errors = 0, passed = 0;
  double lowest_error = 1e9, highest_passed = 0;
  for (size_t i = 0; i < c.results.size(); ++i) {
    const SweepRunResult& r = c.results[i];
    const double height = std::stod(c.plan["runs"][i]["values"].value("input.height_mm", "0"));
    if (r.status == sweep_status::kError) {
      ++errors;
      EXPECT_NE(r.message.find("out of the right arm's reach"), std::string::npos) << r.message;
      lowest_error = std::min(lowest_error, height);
    } else {
      ++passed;
      EXPECT_EQ(r.status, sweep_status::kPassed) << r.message;
      highest_passed = std::max(highest_passed, height);
    }
  }
  EXPECT_GE(errors, 1);
  EXPECT_GE(passed, 1);
  EXPECT_LT(highest_passed, lowest_error) << "the tall ones are those out of reach";
  // The database says so too, with the message.
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open_v2((out / "results.sqlite").c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* s = nullptr;
  ASSERT_EQ(
      sqlite3_prepare_v2(db, "SELECT count(*) FROM runs WHERE status = 'error' AND message LIKE '%reach%'",
                         -1, &s, nullptr),
      SQLITE_OK);
  ASSERT_EQ(sqlite3_step(s), SQLITE_ROW);
  EXPECT_EQ(sqlite3_column_int(s, 0), errors);
  sqlite3_finalize(s);
  sqlite3_close(db);
  // The report shows why.
  const std::string html = readTextFile((out / "sweep.html").string(), "report");
  EXPECT_NE(html.find("out of the right arm&#39;s reach"), std::string::npos);
}

TEST_F(SweepCommandTest, PrintOnlyListsTheTasksForAnotherScheduler) {
  const fs::path sweep = writeSweep("printed", "scenarios: mark.yaml\ndraws: 3\n");
  const fs::path out = root_ / "out dir";  // a space: each line's words stay words
  ASSERT_EQ(run({"sweep", sweep.string(), "--out", out.string(), "--print-only"}, "print").exit_code, 0)
      << log("print");
  std::istringstream lines(log("print"));
  std::vector<std::string> tasks;
  for (std::string line; std::getline(lines, line);) {
    if (line.find("sweep-task") != std::string::npos) tasks.push_back(line);
  }
  ASSERT_EQ(tasks.size(), 3u) << log("print");
  EXPECT_NE(tasks[1].find("'" + out.string() + "' '1'"), std::string::npos) << tasks[1];
  EXPECT_FALSE(fs::exists(fs::path(sweepRunFolder(out.string(), 0)) / "result.json")) << "nothing run";
  // One task run by hand, as a scheduler would, then the status and the
  // collect steps.
  ASSERT_EQ(run({"sweep-task", out.string(), "1"}, "task").exit_code, 0) << log("task");
  ASSERT_EQ(run({"sweep-status", out.string()}, "status").exit_code, 0) << log("status");
  EXPECT_NE(log("status").find("3 runs: 1 passed, 2 not run"), std::string::npos) << log("status");
  EXPECT_EQ(run({"sweep-collect", out.string()}, "collect").exit_code, 1) << log("collect");
  EXPECT_TRUE(fs::exists(out / "results.sqlite"));
  // A folder that is not a sweep's is refused before any work.
  fs::create_directories(root_ / "other");
  std::ofstream(root_ / "other" / "keep.txt") << "mine";
  const ChildExit refused = run({"sweep", sweep.string(), "--out", (root_ / "other").string()}, "refused");
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(log("refused").find("is not a sweep's folder"), std::string::npos) << log("refused");
  EXPECT_TRUE(fs::exists(root_ / "other" / "keep.txt"));
}

// What squeue says of an earlier --slurm call's tasks decides whether the
// sweep may be called again: a task pending or running would run twice, one
// completing (CG: ended, its processes being ended) will not. A stand-in
// squeue on PATH says which, so that this holds without a cluster's timing.
TEST_F(SweepCommandTest, AnEarlierSlurmTaskStillQueuedRefusesTheSweepButOneCompletingDoesNot) {
  const fs::path sweep = writeSweep("queued", "scenarios: mark.yaml\ndraws: 1\n");
  const fs::path out = root_ / "out";
  ASSERT_EQ(run({"sweep", sweep.string(), "--out", out.string(), "--print-only"}, "first").exit_code, 0)
      << log("first");
  fs::create_directories(out / "slurm");
  std::ofstream(out / "slurm" / "jobs.txt") << "41 runs 0-0\n";
  const fs::path bin = root_ / "bin";
  fs::create_directories(bin);
  const fs::path squeue = bin / "squeue";
  const char* path = std::getenv("PATH");
  const std::string old_path = path ? path : "";
  setenv("PATH", (bin.string() + ":" + old_path).c_str(), 1);
  auto squeueSays = [&](const std::string& state) {
    std::ofstream(squeue) << "#!/bin/sh\necho \"$@\" >> '" << (root_ / "squeue-args.txt").string()
                          << "'\necho '41_0 " << state << "'\n";
    fs::permissions(squeue, fs::perms::owner_all);
  };
  squeueSays("R");
  const ChildExit refused = run({"sweep", sweep.string(), "--out", out.string(), "--print-only"}, "running");
  ASSERT_EQ(run({"sweep-status", out.string()}, "status-running").exit_code, 0) << log("status-running");
  squeueSays("CG");
  const ChildExit accepted =
      run({"sweep", sweep.string(), "--out", out.string(), "--print-only"}, "completing");
  ASSERT_EQ(run({"sweep-status", out.string()}, "status-completing").exit_code, 0)
      << log("status-completing");
  setenv("PATH", old_path.c_str(), 1);
  EXPECT_EQ(refused.exit_code, 1) << log("running");
  EXPECT_NE(log("running").find("1 tasks of this sweep are still queued in Slurm (jobs 41)"),
            std::string::npos)
      << log("running");
  EXPECT_NE(log("status-running").find("1 tasks pending or running"), std::string::npos)
      << log("status-running");
  EXPECT_EQ(accepted.exit_code, 0) << log("completing");
  EXPECT_NE(log("completing").find("1 to run"), std::string::npos) << log("completing");
  EXPECT_NE(log("status-completing").find("0 tasks pending or running"), std::string::npos)
      << log("status-completing");
  // The job asked about by its id, one line per task.
  const std::string args = readTextFile((root_ / "squeue-args.txt").string(), "squeue's arguments");
  EXPECT_NE(args.find("-r"), std::string::npos) << args;
  EXPECT_NE(args.find("-j 41"), std::string::npos) << args;
}

// A single-node Slurm cluster of the test's own (tests/slurm_cluster.sh).
class SlurmSweepTest : public SweepCommandTest {
 protected:
  void SetUp() override {
    SweepCommandTest::SetUp();
    ChildSpec check;
    check.argv = {kSlurmCluster, "available"};
    check.stdout_path = (root_ / "available.log").string();
    check.stderr_path = "=stdout";
    if (!runChild(check).succeeded())
      GTEST_SKIP() << "Slurm is not installed (tools/install-dependencies.sh installs slurm-wlm and munge): "
                   << log("available");
    // A short folder: munge's socket path must fit in a sockaddr_un.
    cluster_ = fs::path("/tmp") / ("baxter-slurm-" + std::to_string(getpid()));
    fs::remove_all(cluster_);
    ChildSpec start;
    start.argv = {kSlurmCluster, "start", cluster_.string()};
    start.stdout_path = (root_ / "cluster.log").string();
    start.stderr_path = (root_ / "cluster.err").string();
    started_ = true;
    const ChildExit started = runChild(start);
    ASSERT_TRUE(started.succeeded()) << readTextFile(start.stdout_path, "log")
                                     << readTextFile(start.stderr_path, "log");
    const std::string line = readTextFile(start.stdout_path, "log");
    const size_t at = line.find("SLURM_CONF=");
    ASSERT_NE(at, std::string::npos) << line;
    std::string conf = line.substr(at + 11);
    conf = conf.substr(0, conf.find('\n'));
    setenv("SLURM_CONF", conf.c_str(), 1);
  }
  void TearDown() override {
    if (started_) {
      ChildSpec stop;
      stop.argv = {kSlurmCluster, "stop", cluster_.string()};
      stop.stdout_path = (root_ / "stop.log").string();
      stop.stderr_path = "=stdout";
      EXPECT_TRUE(runChild(stop).succeeded()) << log("stop");
      fs::remove_all(cluster_);
    }
    unsetenv("SLURM_CONF");
  }
  fs::path cluster_;
  bool started_ = false;
};

TEST_F(SlurmSweepTest, AJobArrayGivesTheSameResultsAsLocalRuns) {
  const fs::path sweep =
      writeSweep("slurm",
                 "scenarios: mark.yaml\nseed: 9\ndraws: 4\n"
                 "grid:\n  planning.max_speed: [0.03, 0.05]\n"
                 "random:\n  perturbations.gravity_model_mass_error: {uniform: [0, 0.08]}\n");
  const fs::path on_slurm = root_ / "slurm", local = root_ / "local";
  const ChildExit submitted =
      run({"sweep", sweep.string(), "--out", on_slurm.string(), "--slurm", "--max-parallel", "2"}, "slurm");
  ASSERT_EQ(submitted.exit_code, 0) << log("slurm");
  EXPECT_NE(log("slurm").find("submitted job"), std::string::npos) << log("slurm");
  ASSERT_EQ(run({"sweep", sweep.string(), "--out", local.string(), "--jobs", "2"}, "local").exit_code, 0)
      << log("local");
  const SweepCollection a = collectSweep(on_slurm.string()), b = collectSweep(local.string());
  ASSERT_EQ(a.results.size(), 8u);
  ASSERT_EQ(b.results.size(), 8u);
  for (size_t i = 0; i < a.results.size(); ++i) {
    EXPECT_EQ(a.results[i].status, sweep_status::kPassed) << i << ": " << a.results[i].message;
    EXPECT_EQ(a.results[i].hash, b.results[i].hash);
    EXPECT_EQ(drawingFigures(a.results[i].metrics), drawingFigures(b.results[i].metrics)) << "run " << i;
    EXPECT_GT(drawingFigures(a.results[i].metrics).size(), 20u);
  }
  EXPECT_TRUE(fs::exists(on_slurm / "slurm" / "jobs.txt"));
  ASSERT_EQ(run({"sweep-status", on_slurm.string()}, "status").exit_code, 0) << log("status");
  EXPECT_NE(log("status").find("8 runs: 8 passed"), std::string::npos) << log("status");
  EXPECT_NE(log("status").find("0 tasks pending or running"), std::string::npos) << log("status");
}

TEST_F(SlurmSweepTest, ATaskKilledBySlurmIsRecordedAsAnError) {
  const fs::path sweep = writeSweep("killed", "scenarios: mark.yaml\ndraws: 1\n");
  const fs::path out = root_ / "out";
  ChildSpec spec;
  spec.argv = {kProgram, "sweep", sweep.string(), "--out", out.string(), "--slurm"};
  spec.stdout_path = (root_ / "sweep.log").string();
  spec.stderr_path = "=stdout";
  const pid_t pid = startChild(spec);
  ASSERT_GT(pid, 0);
  // Once the task runs (Slurm has opened its log), it is killed as a time
  // or memory limit would: SIGKILL, no chance to write its result.
  const fs::path task_log = out / "slurm" / "task-0-0.log";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(task_log) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_TRUE(fs::exists(task_log)) << log("sweep");
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  std::string job;
  std::ifstream(out / "slurm" / "jobs.txt") >> job;
  ChildSpec cancel;
  cancel.argv = {"scancel", "--full", "--signal=KILL", job};
  cancel.stdout_path = (root_ / "scancel.log").string();
  cancel.stderr_path = "=stdout";
  ASSERT_TRUE(runChild(cancel).succeeded()) << log("scancel");
  const ChildExit exit = waitChild(pid);
  EXPECT_EQ(exit.exit_code, 1) << log("sweep");
  const SweepCollection c = collectSweep(out.string());
  ASSERT_EQ(c.results.size(), 1u);
  EXPECT_EQ(c.results[0].status, sweep_status::kError) << log("sweep");
  // Slurm sends SIGTERM first (the task writes that it was stopped), then
  // SIGKILL (it writes nothing): either way the run is an error, not a run
  // to do again unasked.
  EXPECT_NE(c.results[0].message.find("the run's Slurm task"), std::string::npos) << c.results[0].message;
  EXPECT_EQ(run({"sweep", sweep.string(), "--out", out.string(), "--print-only"}, "again").exit_code, 0);
  EXPECT_NE(log("again").find("0 to run, 1 already done"), std::string::npos) << log("again");
}

TEST_F(SlurmSweepTest, NoWaitReturnsAtOnceAndCollectGathersLater) {
  const fs::path sweep = writeSweep("later", "scenarios: mark.yaml\ndraws: 2\n");
  const fs::path out = root_ / "out";
  ASSERT_EQ(run({"sweep", sweep.string(), "--out", out.string(), "--slurm", "--no-wait"}, "submit").exit_code,
            0)
      << log("submit");
  EXPECT_NE(log("submit").find("sweep-collect"), std::string::npos) << log("submit");
  // While its tasks run (a drawing takes seconds), the sweep again on the
  // same folder is refused: it would run them twice.
  const ChildExit twice = run({"sweep", sweep.string(), "--out", out.string(), "--slurm"}, "twice");
  EXPECT_EQ(twice.exit_code, 1) << log("twice");
  EXPECT_NE(log("twice").find("still queued in Slurm"), std::string::npos) << log("twice");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  for (;;) {
    const SweepCollection c = collectSweep(out.string());
    int done = 0;
    for (const SweepRunResult& r : c.results) done += r.status != sweep_status::kNotRun;
    if (done == 2 || std::chrono::steady_clock::now() > deadline) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  ASSERT_EQ(run({"sweep-collect", out.string()}, "collect").exit_code, 0) << log("collect");
  EXPECT_NE(log("collect").find("2 runs: 2 passed"), std::string::npos) << log("collect");
}

}  // namespace
}  // namespace baxter
