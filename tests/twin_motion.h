// Test helpers that move the twin's arms: joint-space moves in position
// mode, pen placement over the sheet from the twin's ground truth, and a
// drawing run on the twin.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "control/joint_move.h"
#include "mujoco_twin.h"
#include "session/drawing_run.h"
#include "vision/pose_solver.h"

namespace baxter::test {

// A drawing run on the twin through robot (the twin itself or a backend
// in front of it), with the twin's model, poses and truth.
inline DrawingRunSetup twinSetup(RobotBackend& robot, MujocoTwin& twin) {
  DrawingRunSetup setup;
  setup.robot = &robot;
  setup.model = &twin.scene().robot();
  setup.poses = &twin.scene().poses();
  setup.truth = &twin;
  return setup;
}

// A scenario drawn in a twin of its own, start to finish.
inline DrawingRunResult drawInTwin(const Scenario& scenario) {
  MujocoTwin twin(scenario.twin);
  return runDrawing(scenario, planScenario(scenario), twinSetup(twin, twin));
}

// A number of a run's metrics.json; a test failure and NaN when it is not one.
inline double metric(const DrawingRunResult& run, const char* key) {
  const auto at = run.metrics.find(key);
  if (at == run.metrics.end() || !at->is_number()) {
    ADD_FAILURE() << key << " is not a number in metrics.json";
    return std::nan("");
  }
  return at->get<double>();
}

// Joint positions that put the right pen tip at a sheet point, height_m
// above the paper (negative: below it), the pen perpendicular to the sheet.
inline JointVector penAt(const MujocoTwin& twin, const Eigen::Vector2d& sheet_point, double height_m,
                         const JointVector& seed) {
  const ArmChain chain = twin.scene().robot().armChain("base", "right_pen_tip");
  PoseTarget target;
  target.pose = twin.trueSheetPose() * Eigen::Translation3d(sheet_point.x(), sheet_point.y(), -height_m);
  target.free_rotation_about_z = true;
  const PoseSolution solution = solvePose(chain, target, seed);
  if (!solution.converged) throw std::runtime_error("pen target out of reach in the test");
  return solution.q;
}

// Moves the right arm along a straight joint-space line to target over
// seconds with a minimum-jerk profile (a compliant arm lags behind abrupt
// starts and stops), in position mode at full speed ratio, holding the left
// arm; calls each_tick after every tick.
inline void moveRightArm(MujocoTwin& twin, const JointVector& target, double seconds,
                         const std::function<void()>& each_tick = {}, bool smooth = true) {
  JointMove move;
  move.seconds = seconds;
  move.minimum_jerk = smooth;
  // Where the left arm truly is, not its reading in encoder steps: holding
  // a reading would move the hand camera by up to half a step.
  move.other_hold = twin.scene().armPositions("left");
  if (each_tick) move.each_tick = [&each_tick](int, int) { each_tick(); };
  baxter::moveRightArm(twin, target, move);
}

// Holds both arms where they are commanded for seconds.
inline void holdFor(MujocoTwin& twin, double seconds, const std::function<void()>& each_tick = {}) {
  const int ticks = static_cast<int>(seconds / twin.controlPeriod());
  for (int t = 0; t < ticks; ++t) {
    twin.waitForNextTick();
    if (each_tick) each_tick();
  }
}

}  // namespace baxter::test
