// compare's and a sweep's runs: each its own process (a forked copy of this
// one where it can be), a few at a time, stop requests passed on to each
// once.
#pragma once

#include <sys/types.h>
#include <functional>
#include <string>
#include <vector>

#include "io/child_process.h"

namespace baxter {

// One run of one scenario: a sweep's task (`program sweep-task DIR INDEX`).
struct CompareJob {
  std::string name;  // the scenario's name
  int index = 0;     // the run's index in its sweep
  int run = 0;       // the run's number within its scenario, 0 for the first
  int seed = 0;
  std::string relative;  // its folder within the sweep's (runs/NNNNNN)
  std::string out;       // its result folder
  std::vector<std::string> argv;
  // The same run in a forked copy of this process when it can be
  // (ChildSpec::in_process); argv otherwise.
  std::function<int()> in_process;
  std::string log;  // its standard error; standard output is discarded
  pid_t pid = -1;
  ChildExit exit;
  bool done = false;
  // The run finished its drawing: passed, or missed its bounds.
  bool drew() const;
};

// What a run's exit status says, for the tables: "passed", "bounds missed",
// "interrupted", "error (exit status 1)", ...
std::string jobStatus(const CompareJob& job);

// Runs every job's argv (no shell), at most `jobs` at once, with a line of
// progress on standard error as each ends ("what: 3 of 8 runs done
// (describe(job)), 12 s"; by default the scenario's name, the run's number
// and jobStatus). A stop request starts no more runs and is passed to each
// running one once; returns when none runs.
void runCompareJobs(std::vector<CompareJob>& queue, int jobs, const char* what = "compare",
                    const std::function<std::string(const CompareJob&)>& describe = {});

}  // namespace baxter
