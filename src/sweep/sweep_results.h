// A sweep's results: each run's own result file (written by the run's task
// alone, so that many tasks on many hosts never share a writer), merged by
// the collect step into one SQLite table, and the sweep's report.
//
// Folder layout (DIR):
//   sweep.json              the plan: every run's index, group, seed, values, hash
//   runs/NNNNNN/scenario.yaml   the run's whole scenario (`baxter-draw run` reproduces it)
//   runs/NNNNNN/result.json     its status, host, wall time and metrics, once it ended
//   runs/NNNNNN/out/            its result folder (pictures, log, metrics.json)
//   results.sqlite, sweep.html, sweep_*.png   the collect step's
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace baxter {

// A run's status in results.sqlite and sweep-status.
namespace sweep_status {
inline constexpr const char* kPassed = "passed";
inline constexpr const char* kFailedBounds = "failed bounds";  // drawn, but a bound missed
inline constexpr const char* kError = "error";                 // not drawn: the message says why
inline constexpr const char* kInterrupted = "interrupted";     // stopped by a signal; run again
inline constexpr const char* kNotRun = "not run";
}  // namespace sweep_status

// What a run's task writes when the run ends (runs/NNNNNN/result.json).
struct SweepRunResult {
  int index = -1;
  std::string hash;  // of the scenario it ran
  std::string status = sweep_status::kNotRun;
  std::string message;  // the error, or the bounds missed
  std::string host;
  double wall_time_s = 0.0;  // of the task, from its process's start
  nlohmann::json metrics;    // the run's metrics.json (null when it made none)
};

// The folder of run index within a sweep's folder.
std::string sweepRunFolder(const std::string& sweep_dir, int index);

nlohmann::json sweepRunResultJson(const SweepRunResult& result);

// Reads a result file; a missing, unreadable or malformed one is "not run"
// (a task killed before it wrote its file).
SweepRunResult readSweepRunResult(const std::string& path);

// Run index's result in a sweep's folder when it is a result of the
// scenario with that hash; otherwise "not run" (a result of another
// scenario, the sweep file changed since, is not this run's).
SweepRunResult readSweepRunResult(const std::string& sweep_dir, int index, const std::string& hash);

// Writes a run's result file (runs/NNNNNN/result.json of result.index),
// atomically.
void writeSweepRunResult(const std::string& sweep_dir, const SweepRunResult& result);

// Whether a run needs running again: never ended, interrupted, run with
// another scenario (the sweep file changed), or it failed and retry_failed.
bool sweepRunWanted(const SweepRunResult& result, const std::string& hash, bool retry_failed);

// Every run of the plan (sweep.json, parsed) with its result.
struct SweepCollection {
  nlohmann::json plan;
  std::vector<SweepRunResult> results;  // by index; "not run" where none
};

// Reads sweep.json and every run's result file.
SweepCollection collectSweep(const std::string& sweep_dir);

// Counts by status, for sweep-status and progress lines:
// "8 runs: 6 passed, 1 failed bounds, 1 not run".
std::string sweepStatusLine(const SweepCollection& collection);

// Writes results.sqlite (replaced whole, atomically): the table runs, one
// row per run: run, group_label, base, draw, seed, hash, status, message,
// host, wall_time_s, score, one column per varied field (named by the
// field, "controller.type"), then one per metric that is a number or a
// truth value in any run; and the table axes (field, kind: grid or
// random). Throws naming the file.
void writeSweepDatabase(const SweepCollection& collection, const std::string& path);

// Spearman's rank correlation of two equally long series (ties ranked by
// their mean rank); NaN with fewer than three pairs or a constant series.
double rankCorrelation(const std::vector<double>& x, const std::vector<double>& y);

// The report: sweep.html and the box-plot pictures beside it (gnuplot, one
// picture per main metric, one box per group), written into sweep_dir.
// Returns a note when the plots could not be drawn (empty: drawn).
std::string writeSweepReport(const SweepCollection& collection, const std::string& sweep_dir);

// The metrics the report plots and the database indexes, in order.
const std::vector<std::string>& sweepMainMetrics();

// Keeps the pictures of failed runs and of the best and worst `keep` runs
// of each group, and removes the bulky files (log.csv, plots, camera
// pictures) of the other runs, largest folders first, until the run
// folders take at most budget_bytes. Returns the number of runs trimmed.
int trimSweepRuns(const SweepCollection& collection, const std::string& sweep_dir, int keep,
                  std::uintmax_t budget_bytes);

}  // namespace baxter
