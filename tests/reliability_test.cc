// The rules that keep a user's files and a run's verdict safe: the result
// folder replaces only what this project made, child programs never go
// through a shell, and a metric that cannot be measured fails its bound.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <atomic>
#include <chrono>
#include <future>
#include <thread>

#include <filesystem>
#include <fstream>
#include <limits>
#include <new>
#include <stdexcept>

#include "io/child_process.h"
#include "io/interrupt.h"
#include "io/result_folder.h"
#include "io/text_file.h"
#include "io/time_limited.h"
#include "report/drawing_report.h"

namespace baxter {
namespace {

namespace fs = std::filesystem;

class ReliabilityTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("baxter-reliability-" + std::to_string(getpid()) + "-" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  static void write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }
  static std::string read(const fs::path& path) { return readTextFile(path.string(), "test file"); }

  std::string errorOf(const std::function<void()>& f) {
    try {
      f();
    } catch (const std::exception& e) {
      return e.what();
    }
    return "";
  }

  fs::path root_;
};

TEST_F(ReliabilityTest, AFolderThisProgramDidNotMakeIsRefusedAndKept) {
  const fs::path mine = root_ / "thesis";
  fs::create_directories(mine);
  write(mine / "chapter1.tex", "years of work");
  const std::string error = errorOf([&] { ResultFolder folder(mine.string()); });
  EXPECT_NE(error.find("is not a result of this program"), std::string::npos) << error;
  EXPECT_EQ(read(mine / "chapter1.tex"), "years of work");
  EXPECT_FALSE(fs::exists(root_ / "thesis.previous"));
  // Nothing was left beside it either.
  EXPECT_EQ(std::distance(fs::directory_iterator(root_), fs::directory_iterator()), 1);
}

TEST_F(ReliabilityTest, AFileGivenAsTheOutputIsRefusedAndKept) {
  const fs::path file = root_ / "notes.txt";
  write(file, "keep me");
  const std::string error = errorOf([&] { checkResultTarget(file.string()); });
  EXPECT_NE(error.find("is not a folder"), std::string::npos) << error;
  EXPECT_EQ(read(file), "keep me");
}

TEST_F(ReliabilityTest, AnUnmarkedPreviousFolderIsRefusedBeforeAnyWork) {
  write(root_ / "x", "");
  fs::remove(root_ / "x");
  fs::create_directories(root_ / "out.previous");
  write(root_ / "out.previous" / "data", "mine");
  const std::string error = errorOf([&] { checkResultTarget((root_ / "out").string()); });
  EXPECT_NE(error.find("out.previous"), std::string::npos) << error;
  EXPECT_EQ(read(root_ / "out.previous" / "data"), "mine");
}

TEST_F(ReliabilityTest, AResultReplacesOnlyAnEarlierResultAndKeepsItAsPrevious) {
  const fs::path out = root_ / "out";
  {
    ResultFolder first(out.string());
    write(fs::path(first.path()) / "metrics.json", "first");
    first.finish();
  }
  EXPECT_TRUE(isResultFolder(out.string()));
  {
    ResultFolder second((out.string() + "/"));  // a trailing slash names the same folder
    EXPECT_EQ(second.target(), out.string());
    write(fs::path(second.path()) / "metrics.json", "second");
    second.finish(ResultState::kInterrupted);
  }
  EXPECT_EQ(read(out / "metrics.json"), "second");
  EXPECT_EQ(read(root_ / "out.previous" / "metrics.json"), "first");
  EXPECT_NE(read(out / kResultMarker).find("interrupted"), std::string::npos);
}

TEST_F(ReliabilityTest, AFolderMarkedBeforeItsLastFileKeepsItsStateUnlessItChanges) {
  const fs::path out = root_ / "out";
  {
    ResultFolder failed(out.string());
    failed.mark(ResultState::kFailed);
    EXPECT_NE(read(fs::path(failed.path()) / kResultMarker).find("failed"), std::string::npos);
    write(fs::path(failed.path()) / "metrics.json", "last");
    failed.finish(ResultState::kFailed);
  }
  EXPECT_NE(read(out / kResultMarker).find("failed"), std::string::npos);
  EXPECT_TRUE(isResultFolder(out.string()));
  {
    ResultFolder changed(out.string());
    changed.mark(ResultState::kComplete);
    changed.finish(ResultState::kInterrupted);  // a stop request while writing
  }
  EXPECT_NE(read(out / kResultMarker).find("interrupted"), std::string::npos);
}

TEST_F(ReliabilityTest, AResultOfAnEarlierVersionIsStillOurs) {
  const fs::path old = root_ / "old";
  fs::create_directories(old);
  for (const char* file : {"metrics.json", "scenario.yaml", "report.html", "drawn.png", "log.csv"})
    write(old / file, "x");
  EXPECT_TRUE(isResultFolder(old.string()));
  write(old / "thesis.tex", "not ours");
  EXPECT_FALSE(isResultFolder(old.string()));
  fs::remove(old / "thesis.tex");
  fs::create_directories(old / "subfolder");
  EXPECT_FALSE(isResultFolder(old.string()));
}

TEST_F(ReliabilityTest, AnEmptyFolderMayBecomeAResult) {
  fs::create_directories(root_ / "empty");
  ResultFolder folder((root_ / "empty").string());
  folder.finish();
  EXPECT_TRUE(isResultFolder((root_ / "empty").string()));
}

TEST_F(ReliabilityTest, DotAndRootAreNoOutputFolders) {
  for (const std::string bad : {".", "..", "/", "./", "a/..", ""}) {
    EXPECT_FALSE(errorOf([&] { checkResultTarget(bad); }).empty()) << "'" << bad << "' was accepted";
  }
}

TEST_F(ReliabilityTest, AFailedRunLeavesNothingBehind) {
  const fs::path out = root_ / "out";
  std::string partial;
  try {
    ResultFolder folder(out.string());
    partial = folder.path();
    write(fs::path(partial) / "half", "written");
    throw std::runtime_error("the drawing failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_FALSE(fs::exists(partial));
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(ReliabilityTest, PartialFoldersOfDeadProcessesAreRemovedOthersKept) {
  // A process that has ended: its id is free (or someone else's, which we
  // would then keep: the test forks one and reaps it to know it is dead).
  const pid_t dead = fork();
  if (dead == 0) _exit(0);
  int status = 0;
  waitpid(dead, &status, 0);
  const fs::path stale = root_ / ("out.partial-" + std::to_string(dead));
  fs::create_directories(stale);
  write(stale / kResultMarker, "baxter-draw result: in progress\n");
  const fs::path alive = root_ / ("out.partial-" + std::to_string(getppid()));
  fs::create_directories(alive);
  write(alive / kResultMarker, "baxter-draw result: in progress\n");
  const fs::path foreign = root_ / "out.partial-1x";
  fs::create_directories(foreign);
  ResultFolder folder((root_ / "out").string());
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(alive));
  EXPECT_TRUE(fs::exists(foreign));
}

TEST_F(ReliabilityTest, NamesBecomeOneSafePathComponent) {
  EXPECT_EQ(safePathComponent("smiley_impedance"), "smiley_impedance");
  EXPECT_EQ(safePathComponent("../../../x"), "___.._.._x");
  EXPECT_EQ(safePathComponent("a b'c;rm -rf"), "a_b_c_rm_-rf");
  EXPECT_EQ(safePathComponent(""), "unnamed");
  EXPECT_EQ(safePathComponent(".."), "__");
  EXPECT_EQ(safePathComponent(std::string(500, 'a')).size(), 100u);
  for (const std::string name : {"../x", "/etc/passwd", "a/../../b", ".hidden"}) {
    const std::string safe = safePathComponent(name);
    EXPECT_EQ(safe.find('/'), std::string::npos);
    EXPECT_NE(safe.front(), '.');
  }
}

TEST_F(ReliabilityTest, ChildProgramsGetTheirArgumentsWithoutAShell) {
  const fs::path pwned = root_ / "pwned";
  const std::string hostile = "x'; touch " + pwned.string() + "; echo '";
  ChildSpec spec;
  spec.argv = {"printf", "%s", hostile};
  spec.working_dir = root_.string();
  spec.stdout_path = (root_ / "out.txt").string();
  const ChildExit exit = runChild(spec);
  EXPECT_TRUE(exit.succeeded()) << exit.describe();
  EXPECT_EQ(read(root_ / "out.txt"), hostile);
  EXPECT_FALSE(fs::exists(pwned));
}

TEST_F(ReliabilityTest, ChildExitStatusesAndSignalsAreReported) {
  ChildSpec fails;
  fails.argv = {"false"};
  const ChildExit failed = runChild(fails);
  EXPECT_TRUE(failed.started);
  EXPECT_EQ(failed.exit_code, 1);
  EXPECT_FALSE(failed.succeeded());

  ChildSpec killed;
  killed.argv = {"sh", "-c", "kill -TERM $$"};
  const ChildExit signalled = runChild(killed);
  EXPECT_EQ(signalled.signal, SIGTERM);
  EXPECT_FALSE(signalled.succeeded());

  ChildSpec missing;
  missing.argv = {"no-such-program-anywhere"};
  EXPECT_FALSE(runChild(missing).started);
  EXPECT_FALSE(programAvailable("no-such-program-anywhere"));
  EXPECT_TRUE(programAvailable("sh"));

  ChildSpec elsewhere;
  elsewhere.argv = {"pwd"};
  elsewhere.working_dir = root_.string();
  elsewhere.stdout_path = (root_ / "pwd.txt").string();
  EXPECT_TRUE(runChild(elsewhere).succeeded());
  EXPECT_EQ(read(root_ / "pwd.txt"), fs::canonical(root_).string() + "\n");

  // Relative paths, as a report in `--out out/default` gives them: the
  // output file is the caller's out/default/..., not one inside the child's
  // working directory (that made gnuplot exit 126 and the plots go missing).
  const fs::path caller = fs::current_path();
  fs::create_directories(root_ / "out" / "default");
  fs::current_path(root_);
  ChildSpec relative_paths;
  relative_paths.argv = {"pwd"};
  relative_paths.working_dir = "out/default";
  relative_paths.stdout_path = "out/default/relative.txt";
  relative_paths.stderr_path = "=stdout";
  const ChildExit ran = runChild(relative_paths);
  fs::current_path(caller);
  EXPECT_TRUE(ran.succeeded()) << ran.describe();
  EXPECT_EQ(read(root_ / "out" / "default" / "relative.txt"),
            fs::canonical(root_ / "out" / "default").string() + "\n");
}

// A command run in a forked copy of this process: its status, its files
// and folder as an exec'ed child's, an exception as exit 1 with the message
// on its standard error, the parent untouched; and exec when this process
// has another thread.
TEST_F(ReliabilityTest, ACommandRunsInAForkedCopyWithTheChildsFilesAndStatus) {
  ASSERT_TRUE(canRunInForkedCopy()) << "the test process must have a single thread here";
  int touched = 0;
  ChildSpec spec;
  spec.argv = {"false"};  // what would run if the copy could not be forked
  spec.working_dir = root_.string();
  spec.stdout_path = (root_ / "copy.txt").string();
  spec.in_process = [&touched] {
    touched = 1;
    std::cout << (isForkedCopy() ? "forked " : "exec'ed ") << fs::current_path().string() << std::flush;
    return 7;
  };
  const ChildExit exit = runChild(spec);
  EXPECT_TRUE(exit.started);
  EXPECT_EQ(exit.exit_code, 7);
  EXPECT_EQ(touched, 0);  // the copy's memory is its own
  EXPECT_FALSE(isForkedCopy());
  EXPECT_EQ(read(root_ / "copy.txt"), "forked " + fs::canonical(root_).string());

  ChildSpec throws;
  throws.argv = {"/some/where/baxter-draw"};
  throws.stderr_path = (root_ / "copy_error.txt").string();
  throws.in_process = []() -> int { throw std::runtime_error("no such scenario"); };
  const ChildExit failed = runChild(throws);
  EXPECT_EQ(failed.exit_code, 1);
  EXPECT_EQ(read(root_ / "copy_error.txt"), "baxter-draw: no such scenario\n");

  // Another thread: argv is exec'ed instead.
  std::promise<void> done;
  std::thread other([future = done.get_future()]() mutable { future.wait(); });
  EXPECT_FALSE(canRunInForkedCopy());
  ChildSpec threaded;
  threaded.argv = {"true"};
  threaded.in_process = [] { return 3; };
  const ChildExit exec_ed = runChild(threaded);
  done.set_value();
  other.join();
  EXPECT_TRUE(exec_ed.succeeded()) << exec_ed.describe();
}

TEST_F(ReliabilityTest, AStopRequestReachesTheChildOnce) {
  installInterruptHandlers();
  clearInterruptForTests();
  ChildSpec sleeper;
  sleeper.argv = {"sleep", "30"};
  const pid_t pid = startChild(sleeper);
  ASSERT_GT(pid, 0);
  raise(SIGTERM);  // as if the program were asked to stop
  EXPECT_EQ(interruptSignal(), SIGTERM);
  const ChildExit exit = waitChild(pid);
  EXPECT_EQ(exit.signal, SIGTERM);
  EXPECT_EQ(interruptExitStatus(SIGTERM), 143);
  EXPECT_EQ(interruptExitStatus(SIGINT), 130);
  clearInterruptForTests();
}

// A thread that allocates throughout (the twin's renderer) holds a
// ForkQuiet: the fork waits for it, so that the child never inherits a lock
// that thread held (AddressSanitizer's allocator hung children in CI).
TEST_F(ReliabilityTest, TimeLimitedWorkForksOnlyWhenNoThreadIsBusy) {
  std::atomic<bool> released{false};
  std::promise<void> holding;
  std::thread busy([&] {
    const ForkQuiet quiet;
    holding.set_value();
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    released = true;  // before the lock is let go
  });
  holding.get_future().wait();
  // The child's memory is the caller's at the fork: released only if the
  // fork came after the busy thread let go.
  const TimeLimitedOutcome outcome = runTimeLimited(
      [&] {
        if (!released) _exit(5);
      },
      TimeLimits{});
  busy.join();
  EXPECT_EQ(outcome.kind, TimeLimitedOutcome::Kind::kFinished) << outcome.describe();
}

TEST_F(ReliabilityTest, TimeLimitedWorkAlwaysEnds) {
  TimeLimits limits;
  limits.cpu_seconds = 1;
  limits.wall_seconds = 3;  // room for a loaded machine to fork and reap
  // It returns, or throws: finished, and quickly.
  const TimeLimitedOutcome returned = runTimeLimited([] {}, limits);
  EXPECT_EQ(returned.kind, TimeLimitedOutcome::Kind::kFinished) << returned.describe();
  EXPECT_LT(returned.wall_seconds, limits.wall_seconds);
  EXPECT_TRUE(runTimeLimited([] { throw std::runtime_error("refused"); }, limits).finished());
  // It computes for ever: the processor-time limit.
  const TimeLimitedOutcome spinning = runTimeLimited(
      [] {
        for (volatile unsigned long i = 0;; i = i + 1) {
        }
      },
      limits);
  EXPECT_EQ(spinning.kind, TimeLimitedOutcome::Kind::kTimedOut) << spinning.describe();
  // It waits for ever: the wall-clock limit.
  const TimeLimitedOutcome blocked = runTimeLimited([] { pause(); }, limits);
  EXPECT_EQ(blocked.kind, TimeLimitedOutcome::Kind::kTimedOut) << blocked.describe();
  EXPECT_GE(blocked.wall_seconds, limits.wall_seconds);
  EXPECT_LT(blocked.wall_seconds, limits.wall_seconds + 5);
  // It runs out of memory, or ends the process itself.
  EXPECT_EQ(runTimeLimited([] { throw std::bad_alloc(); }, limits).kind,
            TimeLimitedOutcome::Kind::kOutOfMemory);
  const TimeLimitedOutcome exited = runTimeLimited([] { _exit(3); }, limits);
  EXPECT_EQ(exited.kind, TimeLimitedOutcome::Kind::kFailed);
  EXPECT_EQ(exited.describe(), "exit status 3");
  const TimeLimitedOutcome killed = runTimeLimited([] { raise(SIGKILL); }, limits);
  EXPECT_EQ(killed.kind, TimeLimitedOutcome::Kind::kFailed);
  EXPECT_EQ(killed.signal, SIGKILL);
}

TEST_F(ReliabilityTest, TimeLimitedWorkIsNotStoppedByAStopRequest) {
  // The child ignores SIGINT (a terminal's Ctrl-C reaches the whole group):
  // the caller decides what a stop means.
  TimeLimits limits;
  limits.wall_seconds = 10;
  const TimeLimitedOutcome outcome = runTimeLimited(
      [] {
        raise(SIGINT);
        raise(SIGTERM);
      },
      limits);
  EXPECT_TRUE(outcome.finished()) << outcome.describe();
}

TEST_F(ReliabilityTest, InputsMustBeRegularFiles) {
  const fs::path fifo = root_ / "fifo";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(errorOf([&] { readTextFile(fifo.string(), "scenario"); }).find("not a regular file"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { readTextFile(root_.string(), "scenario"); }).find("is a folder"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { readTextFile("/dev/zero", "scenario"); }).find("not a regular file"),
            std::string::npos);
  write(root_ / "big", std::string(2000, 'x'));
  EXPECT_NE(
      errorOf([&] { requireRegularFile((root_ / "big").string(), "scenario", 1000); }).find("too large"),
      std::string::npos);
}

TEST_F(ReliabilityTest, AMetricThatCannotBeMeasuredFailsItsBound) {
  Scenario scenario;
  scenario.bounds.push_back({"chamfer_mm", 0.0, 1.5});
  scenario.bounds.push_back({"coverage", 0.9, 1.0});
  nlohmann::json metrics;
  metrics["chamfer_mm"] = std::numeric_limits<double>::quiet_NaN();
  metrics["coverage"] = 0.95;
  const std::vector<std::string> missed = boundViolations(metrics, scenario);
  ASSERT_FALSE(missed.empty());
  EXPECT_NE(missed.front().find("chamfer_mm could not be measured"), std::string::npos) << missed.front();
  metrics["chamfer_mm"] = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(boundViolations(metrics, scenario).empty());
  metrics["chamfer_mm"] = 1.0;
  EXPECT_TRUE(boundViolations(metrics, scenario).empty());
  // Without a bound on it, an unmeasurable drawing still fails.
  Scenario unbounded;
  metrics["chamfer_mm"] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(boundViolations(metrics, unbounded).empty());
}

TEST_F(ReliabilityTest, HtmlIsEscapedInTextAndAttributes) {
  EXPECT_EQ(htmlEscape("<b>'x' & \"y\""), "&lt;b&gt;&#39;x&#39; &amp; &quot;y&quot;");
}

}  // namespace
}  // namespace baxter
