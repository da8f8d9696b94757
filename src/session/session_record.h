// A drawing session as it is kept once it is over: the scenario it ran, the
// trajectory it followed and what happened. Plain data: a recorder on the
// tool side stores it beside the robot's own recording (hw/ros_recording.h
// writes it into the run's bag), and `baxter-draw report` reads it back.
#pragma once

#include <string>

#include "planning/pen_trajectory.h"
#include "session/drawing_session.h"

namespace baxter {

// What a recording keeps of a session.
struct SessionRecord {
  // The effective scenario, as YAML (it loads back into the same scenario).
  std::string scenario_yaml;
  // The planned trajectory the session followed.
  PenTrajectory trajectory;
  // Kept of it: every control tick (log), the sheet estimate, the camera
  // pictures before and after, the dot search's blobs when it failed, and
  // the outcome (completed, stop_reason, robot_fault, failure,
  // drawing_time_s, session_time_s); read back, the pictures' evaluation is
  // left to DrawingSession::evaluate.
  SessionResult result;
};

}  // namespace baxter
