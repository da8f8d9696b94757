// baxter-twin-ros: the MuJoCo twin served as a stand-in Baxter on ROS.
#include <CLI/CLI.hpp>
#include <iostream>

#include "twin_ros_server.h"

int main(int argc, char** argv) {
  CLI::App app{
      "baxter-twin-ros: the MuJoCo twin of Baxter behind Baxter's own ROS interface (joint states, the four\n"
      "joint command modes and their timeout, enable and state, endpoint state, gravity compensation\n"
      "torques, the three cameras with Baxter's camera services, /robot_description; for Baxter's Python\n"
      "SDK the version parameter, the IK service, both grippers, the head, navigators, I/O, /tf), in real\n"
      "time. The master is ROS_MASTER_URI (default http://localhost:11311). Like the robot it starts\n"
      "disabled; disabled or stopped, its arms sink under gravity."};
  baxter::TwinRosOptions options;
  std::uint64_t seed = 0;
  app.add_option("--scenario", options.scenario_path,
                 "scenario file (YAML): the sheet, perturbations and seed");
  auto* seed_option = app.add_option("--seed", seed, "seed, instead of the scenario's");
  app.add_option("--master", options.master_uri, "ROS master URI, instead of ROS_MASTER_URI");
  app.add_option("--joint-state-rate", options.joint_state_rate,
                 "Hz, until /robot/joint_state_publish_rate says")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_option("--camera-fps", options.camera_fps, "Hz of the left hand camera (until /cameras/open says)")
      ->check(CLI::Range(1.0, 60.0))
      ->capture_default_str();
  app.add_flag("!--no-camera", options.camera, "every camera stays silent (a fault to test against)");
  app.add_flag("--estop", options.estop, "the e-stop is pressed: the robot cannot be enabled");
  app.add_flag("--enabled", options.start_enabled, "start enabled");
  std::string scene = "drawing";
  app.add_option("--scene", scene,
                 "drawing: the table, the drawing board and the sheet with its dots; empty: none of them, "
                 "nothing within the arms' reach")
      ->check(CLI::IsMember({"drawing", "empty"}))
      ->capture_default_str();
  app.add_option("--start-pose", options.start_pose,
                 "the arms' pose at start, one of models/poses.yaml (neutral, untuck, drawing_ready, "
                 "final_picture; default: the scenario's, drawing_ready)");
  app.add_option("--duration", options.duration, "s of robot time to serve, then stop (0: until Ctrl-C)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--truth-out", options.truth_out,
                 "folder for the twin's truth when it stops (truth.json: the true sheet pose, camera mount, "
                 "pen tip, contacts; truth_ink.png: the ink on the paper); baxter-draw report BAG --truth "
                 "FOLDER judges a run by it");
  app.add_flag("--quiet", options.quiet, "no status lines");
  CLI11_PARSE(app, argc, argv);
  if (*seed_option) options.seed = seed;
  options.empty_scene = scene == "empty";
  try {
    return baxter::serveTwinOverRos(options);
  } catch (const std::exception& e) {
    std::cerr << "baxter-twin-ros: " << e.what() << "\n";
    return 1;
  }
}
