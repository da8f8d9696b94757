// The game loop: the terminal opponent on fake streams, and whole headless
// games in the twin against the simulated person (scripted, perfect and
// faint), each held to the result the game's logic predicts.
#include <gtest/gtest.h>

#include <chrono>
#include <sstream>
#include <stdexcept>

#include "control/controller_factory.h"
#include "game/game_session.h"
#include "game/simulated_person.h"
#include "mujoco_twin.h"

namespace baxter {
namespace {

TEST(Game, TerminalOpponentAsksWhoStartsAndWaitsForEnterAfterEachMove) {
  std::istringstream in("maybe\n  R \nperson\n\n");
  std::ostringstream out;
  TerminalOpponent person(in, out);
  EXPECT_EQ(person.askWhoStarts(), Player::kRobot);
  EXPECT_NE(out.str().find("Please answer r"), std::string::npos) << out.str();
  EXPECT_EQ(person.askWhoStarts(), Player::kPerson);
  MoveRequest request;
  request.board.cells[4] = Mark::kCircle;
  request.attempt = 2;
  request.problem = "the mark is too faint";
  person.waitForMove(request);  // the empty line: Enter
  const std::string shown = out.str();
  EXPECT_NE(shown.find("I could not take your move: the mark is too faint"), std::string::npos) << shown;
  EXPECT_NE(shown.find("1 | 2 | 3"), std::string::npos) << shown;
  EXPECT_NE(shown.find("4 | o | 6"), std::string::npos) << shown;
  EXPECT_NE(shown.find("press Enter"), std::string::npos) << shown;
  person.moveSeen(Player::kRobot, 8, Mark::kCircle);
  person.gameOver("robot");
  EXPECT_NE(out.str().find("I played o in cell 9"), std::string::npos);
  EXPECT_NE(out.str().find("I won."), std::string::npos);
  // The terminal closes: a clear error, not a hang.
  EXPECT_THROW(person.waitForMove(request), std::runtime_error);
  std::istringstream empty("");
  TerminalOpponent gone(empty, out);
  EXPECT_THROW(gone.askWhoStarts(), std::runtime_error);
}

// A game in a fresh twin, set up as baxter-draw play sets it up.
struct TwinGame {
  explicit TwinGame(std::uint64_t seed) : twin(configFor(seed)) {
    const GameSetup setup = defaultGameSetup(twin.config().scene, twin.scene().poses().get("drawing_ready"),
                                             twin.config().control_period);
    config = setup.game;
    controller = makeController(setup.controller, twin.scene().robot().armChain("base", "right_pen_tip"));
  }
  static TwinConfig configFor(std::uint64_t seed) {
    TwinConfig c;
    c.seed = seed;
    return c;
  }
  GameResult play(Opponent& person) {
    GameSession session(twin, twin.scene().robot(), config, *controller, &twin);
    return session.play(person, [](const std::string& line) { std::printf("  %s\n", line.c_str()); });
  }
  MujocoTwin twin;
  GameConfig config;
  std::unique_ptr<DrawingController> controller;
};

// The game's logic alone, with the person playing the lowest free cell:
// the person's cells in turn and the winner.
std::vector<int> careless(Player first, Mark person, Mark& winner) {
  GameBoard board;
  std::vector<int> cells;
  Player turn = first;
  while (!board.over()) {
    if (turn == Player::kRobot) {
      board.cells[minimaxMove(board, otherMark(person)).cell] = otherMark(person);
    } else {
      cells.push_back(board.freeCells().front());
      board.cells[cells.back()] = person;
    }
    turn = turn == Player::kRobot ? Player::kPerson : Player::kRobot;
  }
  winner = board.winner();
  return cells;
}

TEST(Game, AFullHeadlessGameInTheTwinEndsWithTheRightResult) {
  const auto start = std::chrono::steady_clock::now();
  Mark expected_winner = Mark::kEmpty;
  const std::vector<int> cells = careless(Player::kPerson, Mark::kCross, expected_winner);
  ASSERT_EQ(expected_winner, Mark::kCircle);  // the careless person loses to minimax
  std::string script = "script:";
  for (int cell : cells) script += std::to_string(cell + 1) + ",";
  script.pop_back();

  TwinGame game(11);
  game.config.first = Player::kPerson;
  game.config.person_mark = Mark::kCross;
  SimulatedPersonConfig person_config;
  person_config.sheet_move_probability = 1.0;  // the sheet comes back moved every time
  SimulatedPerson person(game.twin, game.config.board, makeMoveChooser(script, 11), person_config, 11);
  const Eigen::Isometry3d sheet_before = game.twin.trueSheetPose();
  const GameResult result = game.play(person);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%s: %s after %zu moves in %.1f s, board coverage %.3f\n", script.c_str(),
              result.winner.c_str(), result.moves.size(), seconds,
              result.drawings.front().result.expected_vs_drawn.coverage);

  EXPECT_EQ(result.winner, "robot");
  EXPECT_GT((game.twin.trueSheetPose().translation() - sheet_before.translation()).norm(), 0.002);
  // Every move where the logic puts it: the person's seen in their cells,
  // the robot's minimax answers to them.
  GameBoard board;
  size_t person_move = 0;
  for (const GameMove& move : result.moves) {
    if (move.player == Player::kPerson) {
      ASSERT_LT(person_move, cells.size());
      EXPECT_EQ(move.cell, cells[person_move++]) << "move " << move.number;
      EXPECT_EQ(move.attempts, 1);
    } else {
      EXPECT_EQ(move.cell, minimaxMove(board, Mark::kCircle).cell) << "move " << move.number;
    }
    board.cells[move.cell] = move.mark;
  }
  EXPECT_EQ(person_move, cells.size());
  EXPECT_EQ(board.cells, result.board.cells);
  // The drawings: the board, and each robot mark alone in its cell.
  ASSERT_EQ(result.drawings.size(), 1 + (result.moves.size() - cells.size()));
  EXPECT_GE(result.drawings.front().result.expected_vs_drawn.coverage, 0.9);
  for (size_t i = 1; i < result.drawings.size(); ++i) {
    const DrawingComparison& c = result.drawings[i].result.expected_vs_drawn;
    EXPECT_GE(c.coverage, 0.9) << result.drawings[i].name;
    EXPECT_LT(c.spurious_ink, 0.1) << result.drawings[i].name;  // the board and the other marks do not count
  }
  EXPECT_LT(seconds, 60.0);
}

TEST(Game, AFaintPersonIsAskedAgainAndPerfectPlayAgainstMinimaxDraws) {
  TwinGame game(12);
  game.config.first = Player::kRobot;
  game.config.person_mark = Mark::kCircle;
  SimulatedPersonConfig pencil;
  pencil.darkness = 0.3;  // each mark too light at first, then gone over in full ink
  SimulatedPerson person(game.twin, game.config.board, makeMoveChooser("perfect", 12), pencil, 12);
  const GameResult result = game.play(person);
  EXPECT_EQ(result.winner, "draw");
  EXPECT_EQ(result.moves.size(), 9u);
  for (const GameMove& move : result.moves) {
    if (move.player == Player::kPerson) {
      EXPECT_EQ(move.attempts, 2) << "move " << move.number;
    }
  }
  ASSERT_EQ(person.marks().size(), 4u);
  for (size_t i = 0; i < person.marks().size(); ++i)
    EXPECT_EQ(result.moves[2 * i + 1].cell, person.marks()[i].cell);
}

TEST(Game, AScriptedCellTakenByTheRobotIsAnErrorNamingIt) {
  TwinGame game(13);
  game.config.first = Player::kRobot;
  const int robot_cell = minimaxMove(GameBoard{}, Mark::kCircle).cell;
  SimulatedPerson person(game.twin, game.config.board,
                         makeMoveChooser("script:" + std::to_string(robot_cell + 1), 13), {}, 13);
  try {
    game.play(person);
    ADD_FAILURE() << "the game went on";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cell " + std::to_string(robot_cell + 1) + " is already taken"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace baxter
