// A game of tic-tac-toe against the robot (the thesis's section 9) over any
// backend: the robot draws the board, then the robot's moves (minimax, a
// cross or a circle drawn in the cell by a drawing session, the sheet
// estimated again each time) and the person's (seen through an Opponent,
// found by move detection on front views before and after) alternate until
// the game is over.
#pragma once

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "backend/robot_backend.h"
#include "backend/simulation_truth.h"
#include "control/controller_config.h"
#include "control/drawing_controller.h"
#include "game/move_detection.h"
#include "game/tictactoe.h"
#include "model/robot_model.h"
#include "planning/shapes.h"
#include "planning/stroke_plan.h"
#include "session/drawing_session.h"

namespace baxter {

enum class Player { kRobot, kPerson };

// "robot" or "person".
const char* playerName(Player player);

// What the person is asked for.
struct MoveRequest {
  GameBoard board;           // the marks so far
  Mark mark = Mark::kCross;  // the person's
  int attempt = 1;           // 2 and more: the last mark was not taken
  std::string problem;       // why it was not, empty on the first attempt
};

// The person, as the game sees them: someone who draws a mark on the
// sheet when asked. A simulated person (game/simulated_person.h) draws
// into a simulation's paper; a real one is asked at the terminal.
class Opponent {
 public:
  virtual ~Opponent() = default;
  // Returns once the person has drawn a mark and put the sheet back in
  // front of the robot. Throws std::runtime_error when they cannot.
  virtual void waitForMove(const MoveRequest& request) = 0;
  // Told what the game saw and how it ended, to show it; by default nothing.
  virtual void moveSeen(Player /*player*/, int /*cell*/, Mark /*mark*/) {}
  virtual void gameOver(const std::string& /*winner*/) {}
};

// A real person at a terminal: the board on out, "press Enter after your
// move" and a line read from in.
class TerminalOpponent : public Opponent {
 public:
  TerminalOpponent(std::istream& in, std::ostream& out) : in_(in), out_(out) {}
  // Asks who starts until the answer is robot or person (r or p); throws
  // when in ends first.
  Player askWhoStarts();
  void waitForMove(const MoveRequest& request) override;
  void moveSeen(Player player, int cell, Mark mark) override;
  void gameOver(const std::string& winner) override;

 private:
  std::string readLine(const std::string& what);
  std::istream& in_;
  std::ostream& out_;
};

struct GameConfig {
  Player first = Player::kPerson;
  Mark person_mark = Mark::kCross;
  TicTacToeBoard board;             // 150 mm at the drawing zone's centre
  SessionConfig session;            // every drawing's (the initial pose, the sheet, the front view)
  StrokePlanConfig board_planning;  // the board's speeds (its centre and size come from board)
  StrokePlanConfig mark_planning;   // the marks'
  MoveDetectionConfig detection;
  SheetEstimationConfig move_pictures;  // the pictures before and after the person's moves
  int max_attempts = 3;                 // the person is asked this many times for one move
};

// The game as `baxter-draw play` sets it up, with the controller that draws:
// the default scenario's operational-space impedance controller (its board
// and marks come out the best of the four), the board at 0.05 m/s (at the
// thesis's 0.1 m/s its line ends come short: coverage 0.89 against
// 0.94-0.98 at the seeds tried) and the marks at the thesis's 0.025 m/s.
struct GameSetup {
  GameConfig game;
  ControllerConfig controller;
};
GameSetup defaultGameSetup(const SceneConfig& scene, const BothArms& initial_pose, double control_period);

// One drawing by the robot: the board or a mark. result.drawn and
// result.expected_vs_drawn hold only the ink this drawing added.
struct GameDrawing {
  std::string name;  // "board" or "move 3: o in cell 5"
  int move = 0;      // 0 for the board
  SessionResult result;
  double wall_time_s = 0.0;  // computer time the drawing took
  // The true sheet pose while it was drawn, when the backend knows it.
  bool have_truth = false;
  Eigen::Isometry3d true_rMo = Eigen::Isometry3d::Identity();
};

struct GameMove {
  int number = 0;  // 1, 2, ...
  Player player = Player::kPerson;
  int cell = -1;  // 0-8
  Mark mark = Mark::kEmpty;
  int attempts = 1;           // the person's: how many times they were asked
  int minimax_value = 0;      // the robot's: minimax value of its move
  double robot_time_s = 0.0;  // robot time at the end of the move
  cv::Mat front_view;         // grey front view after the move
  MoveDetection detection;    // the person's
};

struct GameResult {
  std::string winner;  // "robot", "person" or "draw"
  GameBoard board;
  Player first = Player::kPerson;
  Mark robot_mark = Mark::kCircle, person_mark = Mark::kCross;
  cv::Mat board_front_view;  // after the board was drawn
  std::vector<GameMove> moves;
  std::vector<GameDrawing> drawings;  // the board first
};

class GameSession {
 public:
  // truth may be null (a real robot).
  GameSession(RobotBackend& robot, const RobotModel& model, GameConfig config, DrawingController& controller,
              const SimulationTruth* truth = nullptr);

  // Plays one game to its end. progress gets one line per move. Throws
  // std::runtime_error when a drawing fails or the person's move is not
  // seen after max_attempts.
  GameResult play(Opponent& opponent, const std::function<void(const std::string&)>& progress = {});

 private:
  GameDrawing draw(const std::string& name, int move, const std::string& shape,
                   const StrokePlanConfig& planning, bool only_new_ink);
  cv::Mat frontView();

  RobotBackend& robot_;
  const RobotModel& model_;
  GameConfig config_;
  DrawingController& controller_;
  const SimulationTruth* truth_;
  ArmChain camera_chain_;
};

}  // namespace baxter
