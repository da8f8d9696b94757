// One drawing run, whatever the backend: a scenario's strokes planned, the
// session run on the robot (twin or real), its metrics computed and judged
// against the scenario's bounds. run, compare, play, report and the bench
// all come through here; only opening the backend and writing the folder
// are the programs' own.
#pragma once

#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "backend/robot_backend.h"
#include "backend/simulation_truth.h"
#include "model/joint_poses.h"
#include "model/robot_model.h"
#include "planning/stroke_plan.h"
#include "report/drawing_report.h"
#include "scenario/scenario.h"
#include "session/calibration_run.h"
#include "session/drawing_session.h"

namespace baxter {

// The stroke planner's settings for a set-up.
StrokePlanConfig strokePlanConfig(const DrawingSetup& setup);
// The planner's input for a set-up (a shape or a file).
StrokeSource strokeSource(const DrawingSetup& setup);
// The session's settings for a set-up on a robot whose poses are known.
SessionConfig sessionConfig(const DrawingSetup& setup, const JointPoses& poses);

// The set-up's strokes, planned; throws one line naming the input when it
// cannot be planned. Notes go to the plan's notes.
StrokePlan planScenario(const DrawingSetup& setup);

// What a run is done on.
struct DrawingRunSetup {
  RobotBackend* robot = nullptr;
  const RobotModel* model = nullptr;
  const JointPoses* poses = nullptr;
  const SimulationTruth* truth = nullptr;  // the twin's; null on the robot
  std::function<void(const SessionProgress&)> progress;
  // The rig's calibration (run --calibration, --calibrate): the drawing
  // runs on the model with its hand camera and pen tip. Null: the model's.
  const RigCalibration* calibration = nullptr;
  // Marks drawn on the sheet before the drawing (run --calibrate's, sheet
  // frame, m): blanked in every picture the drawing is judged by.
  std::vector<Eigen::Vector2d> blanked_marks;
};

// Everything a run gave.
struct DrawingRunResult {
  StrokePlan plan;
  SessionResult session;
  RunContext context;  // what the report needs beside the session
  nlohmann::json metrics;
  std::vector<std::string> violations;  // the bounds missed, as text
  // Whether the drawing passed: completed and every bound met.
  bool passed() const { return session.completed && violations.empty(); }
};

// What failed, as metrics.json's failure has it: the session's failure
// (sheet_not_found, out_of_reach, no_final_picture), else interrupted,
// robot_fault, safe_stop (a controller stopped the drawing) or
// bounds_missed; "" when the drawing passed.
std::string failureOf(const SessionResult& session, const std::vector<std::string>& violations);

// Runs the scenario's drawing (planned by planScenario) and judges it. A
// sheet not found or a drawing out of reach ends it before any motion, a
// stop on the way ends it early: either is a result (completed false,
// session.failure and stop_reason say why) with the pictures taken so far;
// a failed session is held to no bounds.
DrawingRunResult runDrawing(const Scenario& scenario, StrokePlan plan, const DrawingRunSetup& setup);

// Calibrates the rig as the scenario's session.calibration says, on the
// robot of setup (its model as the robot has it), the marks at places
// (calibrationMarkPlaces, ...Around).
RigCalibrationRun calibrateForScenario(const Scenario& scenario, const DrawingRunSetup& setup,
                                       const std::vector<Eigen::Vector2d>& places);

// A calibration's figures for metrics.json (calibration_*), with the
// twin's truth beside them when there is one: the mount's and the pen tip's
// errors after the calibration and before it.
void addCalibrationMetrics(nlohmann::json& metrics, const RigCalibration& calibration,
                           const RigCalibration& model, const SimulationTruth* truth);

// The exit statuses of every program, as the README's table has them.
namespace exit_status {
constexpr int kPassed = 0;         // done, and every bound met
constexpr int kError = 1;          // nothing or not all was done: the message says why
constexpr int kDrawingFailed = 2;  // done, but the drawing missed a bound or could not be judged
}  // namespace exit_status

}  // namespace baxter
