// baxter-draw's play command: tic-tac-toe against the robot, in the twin
// with a simulated person or on the robot with a person at the terminal;
// the pictures of every move, game.json, the drawings' metrics and a
// one-page report.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "backend/robot_backend.h"
#include "backend/twin_config.h"
#include "model/robot_model.h"

namespace baxter {

class MujocoTwin;

struct PlayOptions {
  std::string first;                // "robot" or "person"; empty: the person on the twin, asked on the robot
  std::string mark = "x";           // the person's
  std::string opponent = "random";  // the simulated person: random, perfect or script:CELLS
  bool opponent_given = false;      // --opponent was on the command line
  std::uint64_t seed = 1;
  std::string backend = "sim";
  std::string out_dir;
  bool quiet = false;  // no progress lines
};

// The robot to play with, made in one place: the twin for "sim"; "ros" is
// not built yet and throws the same error as run.
struct PlayBackend {
  std::unique_ptr<RobotBackend> robot;
  MujocoTwin* twin = nullptr;         // the same object when it is the twin, else null
  const RobotModel* model = nullptr;  // the robot's own model (its /robot_description) on ROS, else null
};
PlayBackend openBackend(const std::string& name, const TwinConfig& config);

// What a game gave, for the command's last line and the tests.
struct PlayOutcome {
  nlohmann::json game;     // game.json
  nlohmann::json metrics;  // metrics.json: the board's and every mark's drawing metrics
  double wall_time_s = 0.0;
};

// Plays one game and writes its outputs into options.out_dir (written
// beside it, then moved into place; an earlier result kept as
// out_dir.previous). Throws std::runtime_error with one line on an error.
PlayOutcome playGame(const PlayOptions& options);

}  // namespace baxter
