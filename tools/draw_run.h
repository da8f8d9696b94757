// baxter-draw's run and compare commands: a scenario drawn in the twin (or
// on the robot), with its pictures, metrics, plots and report.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "planning/stroke_plan.h"
#include "scenario/scenario.h"
#include "session/drawing_session.h"

namespace baxter {

// The stroke planner's settings for a scenario.
StrokePlanConfig strokePlanConfig(const Scenario& scenario);
// The planner's input text for a scenario (a shape spec or a file path).
std::string strokeInput(const Scenario& scenario);

// Asks the person at the robot whether it may move to do what plan says
// ("draw the smiley with the right arm"); throws when the answer is not yes
// or when there is no terminal to ask on.
void confirmMotion(const RobotBackend& robot, const std::string& plan);

// The versions of the libraries that made a result (MuJoCo, OpenCV, ViSP),
// for its metrics.
std::map<std::string, std::string> libraryVersions();

struct RunOptions {
  std::string scenario_path;
  std::string out_dir;
  std::optional<int> seed;
  std::string backend = "sim";
  bool quiet = false;      // no progress line
  bool yes = false;        // the robot may move without asking
  bool dry_run = false;    // ROS: everything but sending commands
  std::string master_uri;  // ROS: instead of ROS_MASTER_URI
};

// Everything a run produced, for the command and for compare.
struct RunOutcome {
  nlohmann::json metrics;
  std::vector<std::string> violations;
};

// Runs one scenario and writes its outputs; throws std::runtime_error with
// one line on any error.
RunOutcome runScenario(const RunOptions& options);

// The report command: the pictures, plots, metrics and report of a drawing
// recorded on the robot (run.bag of a ROS run), into out_dir. Only in a
// build with the ROS backend.
RunOutcome reportFromBag(const std::string& bag_path, const std::string& out_dir);

// The compare command: a matrix of scenarios, each run several times with
// its own seed in parallel processes, aggregated into compare.md,
// compare.csv and compare.html in out_dir. Returns the exit status.
int compareScenarios(const std::vector<std::string>& scenarios, int runs, int jobs,
                     const std::string& out_dir, const std::string& program);

}  // namespace baxter
