// The MuJoCo twin behind Baxter's own ROS interface, so that this project's
// ROS build and Baxter's SDK clients can drive it as they drive the robot:
// the same topics, types, rates and behaviours (see the README's table).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace baxter {

struct TwinRosOptions {
  std::string scenario_path;          // the sheet, perturbations and seed (empty: the defaults)
  std::optional<std::uint64_t> seed;  // instead of the scenario's
  std::string master_uri;             // empty: ROS_MASTER_URI, else http://localhost:11311
  int joint_state_rate = 100;         // Hz, Baxter's default (/robot/joint_state_publish_rate changes it)
  double camera_fps = 20.0;           // Hz of the left hand camera
  bool camera = true;                 // false: the camera stays silent (a fault to test against)
  bool estop = false;                 // true: the e-stop is pressed, the robot cannot be enabled
  bool start_enabled = false;         // a real Baxter starts disabled
  bool empty_scene = false;           // true: no table, board or sheet (nothing within reach)
  std::string start_pose;             // a pose of models/poses.yaml to start in (empty: the scenario's)
  double duration = 0.0;              // s of wall time to serve (0: until Ctrl-C)
  bool quiet = false;                 // no status lines
  std::string truth_out;              // a folder for the twin's truth when it stops (empty: none)
};

// Serves the twin until Ctrl-C, SIGTERM or the duration; returns the exit
// status. Throws std::runtime_error on a set-up error (scenario, master).
int serveTwinOverRos(const TwinRosOptions& options);

}  // namespace baxter
