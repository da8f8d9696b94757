// baxter-draw's sweep commands: a sweep file's runs (src/sweep/) executed
// as local processes, as one Slurm job array, or printed for any other
// scheduler; each run's task writing its own result file; the collect step
// merging them into results.sqlite and sweep.html.
#pragma once

#include <string>
#include <vector>

#include "compare_pool.h"
#include "sweep/sweep_plan.h"

namespace baxter {

struct SweepOptions {
  std::string sweep_file;
  std::string out_dir;
  int jobs = 1;             // local processes at once
  bool slurm = false;       // one job array instead
  bool print_only = false;  // the task list, nothing run
  bool no_wait = false;     // Slurm: return once submitted
  bool retry_failed = false;
  // Slurm's options, passed through to sbatch.
  int max_parallel = 0;  // 0: Slurm's own limit
  std::string partition, time, memory;
  std::vector<std::string> sbatch_args;
  // Run folders: the pictures of failed runs and of the best and worst
  // `keep` of each group stay; the rest are trimmed down to this budget.
  int keep = 3;
  double budget_mb = 2000.0;
};

// Writes sweep.json and every run's scenario file into the sweep's folder
// (files already holding the same text are left alone).
void writeSweepPlanFiles(const SweepPlan& plan, const std::string& sweep_dir);

// Runs the runs wanted (indices) as `program sweep-task DIR INDEX` would,
// each in a forked copy of this process (exec'ing that command when this
// process has other threads), at most jobs at once, with a progress line labelled what as
// each ends; a task that died without writing its result file gets one
// saying so. Returns the jobs as they ended.
std::vector<CompareJob> runSweepTasksLocally(const SweepPlan& plan, const std::string& sweep_dir,
                                             const std::vector<int>& wanted, int jobs,
                                             const std::string& program, const char* what);

// The sweep command. Returns the exit status: 0 every run passed, 2 a run
// missed its bounds, 1 a run failed or did not run, 130/143 interrupted;
// with --no-wait or --print-only, 0 once submitted or printed.
int runSweep(const SweepOptions& options, const std::string& program);

// One run of a sweep by its index (what each job array task runs): draws
// it into DIR/runs/NNNNNN/out and writes DIR/runs/NNNNNN/result.json.
// Returns 0 when the result is written (whatever the run's own status),
// 130/143 when interrupted, 1 when no result could be written.
int runSweepTask(const std::string& sweep_dir, int index);

// sweep-status: the runs' counts by status, and the Slurm jobs still queued.
int sweepStatus(const std::string& sweep_dir);

// sweep-collect: results.sqlite and sweep.html from the result files now
// there, and the run folders trimmed to the budget.
int sweepCollect(const std::string& sweep_dir, int keep, double budget_mb);

}  // namespace baxter
