// baxter-draw's run, report and compare commands: a scenario drawn in the
// twin or on the robot (through the core's runDrawing and the one backend
// factory), with its pictures, metrics, plots and report in a result
// folder (io/result_folder.h).
#pragma once

#include <chrono>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace baxter {

struct RunOptions {
  std::string scenario_path;
  std::string out_dir;
  std::optional<int> seed;
  std::string backend = "sim";
  bool quiet = false;      // no progress line
  bool yes = false;        // the robot may move without asking
  bool dry_run = false;    // ROS: everything but sending commands
  std::string master_uri;  // ROS: instead of ROS_MASTER_URI
  // A calibration file (baxter-draw calibrate's calibration.yaml) the
  // drawing runs with; or, with calibrate, the rig calibrated first in the
  // same run, its marks around the drawing on the same sheet.
  std::string calibration_file;
  bool calibrate = false;
  // sim, for the benchmark: every physics step's motor torques (BackendOptions).
  std::vector<double>* motor_torques = nullptr;
};

// What a run gave, for the command's last line, its exit status and compare.
struct RunOutcome {
  nlohmann::json metrics;
  std::vector<std::string> violations;  // bounds missed
  std::string out_dir;                  // where the results are
  // The program's exit status by the README's table.
  int exitStatus() const;
};

// Runs one scenario and writes its outputs; throws std::runtime_error with
// one line on any error (before any work when the output folder is not
// ours to write).
RunOutcome runScenario(const RunOptions& options);

// The calibrate command: the rig calibrated as the scenario says (its
// session.calibration, on its sheet, backend and seed as run takes them),
// calibration.yaml, calibration.json and the pictures written into
// options.out_dir. Exit status 0 calibrated, 1 not (the files say why).
RunOutcome calibrateScenario(const RunOptions& options);

// The report command: the pictures, plots, metrics and report of a drawing
// recorded on the robot (run.bag of a ROS run), into out_dir.
RunOutcome reportFromBag(const std::string& bag_path, const std::string& out_dir,
                         const std::string& truth_dir = "");

// Seconds on the steady clock since start.
inline double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Seconds since this process started, by its start time in /proc/self/stat,
// so that a wall time includes loading the program and its libraries;
// seconds since fallback when that cannot be read.
double secondsSinceProcessStart(std::chrono::steady_clock::time_point fallback);

// The one line a run's or a report's command prints about it.
std::string outcomeLine(const RunOutcome& outcome);

// The compare command: a matrix of scenarios, each run several times with
// its own seed in parallel processes (program, started without a shell),
// aggregated into compare.md, compare.csv and compare.html in out_dir.
// Returns the exit status: 0 every run passed, 2 a drawing missed its
// bounds, 1 a run failed, 130/143 interrupted.
int compareScenarios(const std::vector<std::string>& scenarios, int runs, int jobs,
                     const std::string& out_dir, const std::string& program);

}  // namespace baxter
