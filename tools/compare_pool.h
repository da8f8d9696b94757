// compare's runs: each scenario run as its own `baxter-draw run` process,
// a few at a time, stop requests passed on to each once.
#pragma once

#include <sys/types.h>
#include <functional>
#include <string>
#include <vector>

#include "io/child_process.h"

namespace baxter {

// One run of one scenario.
struct CompareJob {
  std::string scenario;  // its file
  std::string name;      // the scenario's name
  std::string folder;    // its safe folder name under runs/
  int run = 0;           // 0 for the first
  int seed = 0;
  std::string out;  // its result folder; the log beside it, out + ".log"
  // The command, when not `run` of the scenario (a sweep's task), and its
  // log; the log is then stderr_path, stdout discarded.
  std::vector<std::string> argv;
  std::string log;
  pid_t pid = -1;
  ChildExit exit;
  bool done = false;
  // The run finished its drawing: passed, or missed its bounds.
  bool drew() const;
};

// What a run's exit status says, for the tables: "passed", "bounds missed",
// "interrupted", "error (exit status 1)", ...
std::string jobStatus(const CompareJob& job);

// Runs every job as `program run SCENARIO --out OUT --seed SEED --quiet`
// (an argument vector, no shell), or as its argv when given, at most `jobs`
// at once, with a line of progress on standard error as each ends ("what:
// 3 of 8 runs done (describe(job)), 12 s"; by default the scenario's name,
// the run's number and jobStatus). A stop request starts no more runs and
// is passed to each running one once; returns when none runs.
void runCompareJobs(std::vector<CompareJob>& queue, int jobs, const std::string& program,
                    const char* what = "compare",
                    const std::function<std::string(const CompareJob&)>& describe = {});

}  // namespace baxter
