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

// What a game gave, for the command's last line and the tests.
struct PlayOutcome {
  nlohmann::json game;     // game.json
  nlohmann::json metrics;  // metrics.json: the board's and every mark's drawing metrics
  double wall_time_s = 0.0;
};

// Plays one game and writes its outputs into the result folder
// options.out_dir (io/result_folder.h). Throws std::runtime_error with one
// line on an error.
PlayOutcome playGame(const PlayOptions& options);

}  // namespace baxter
