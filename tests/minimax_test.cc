// Tic-tac-toe's rules and the robot's minimax (the thesis's Algorithm 6):
// exhaustively, the robot never loses whatever the opponent plays; faster
// wins first; the opponents' choosers and their errors.
#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>

#include "game/tictactoe.h"

namespace baxter {
namespace {

GameBoard boardOf(const std::string& nine) {
  GameBoard board;
  for (int c = 0; c < kBoardCells; ++c) {
    board.cells[c] = nine[c] == 'x' ? Mark::kCross : nine[c] == 'o' ? Mark::kCircle : Mark::kEmpty;
  }
  return board;
}

TEST(Minimax, WinnerIsTheMarkOfAFullLine) {
  EXPECT_EQ(boardOf("xxx-oo---").winner(), Mark::kCross);
  EXPECT_EQ(boardOf("o--o--o-x").winner(), Mark::kCircle);
  EXPECT_EQ(boardOf("x-o-xo--x").winner(), Mark::kCross);
  EXPECT_EQ(boardOf("x-o-o-o-x").winner(), Mark::kCircle);
  EXPECT_EQ(boardOf("xox-o-ox-").winner(), Mark::kEmpty);
  EXPECT_TRUE(boardOf("xoxxoooxx").over());
  EXPECT_EQ(boardOf("xoxxoooxx").winner(), Mark::kEmpty);
}

struct Tally {
  int games = 0, robot_wins = 0, draws = 0, losses = 0;
};

// Plays every sequence of opponent moves against the robot's minimax.
void playEverything(GameBoard board, Mark robot, bool robot_to_move, Tally& tally) {
  const Mark winner = board.winner();
  if (winner != Mark::kEmpty || board.full()) {
    ++tally.games;
    if (winner == robot) ++tally.robot_wins;
    if (winner == Mark::kEmpty) ++tally.draws;
    if (winner == otherMark(robot)) ++tally.losses;
    return;
  }
  if (robot_to_move) {
    const MinimaxChoice choice = minimaxMove(board, robot);
    ASSERT_TRUE(board.isFree(choice.cell));
    ASSERT_GE(choice.value, 0) << "minimax expects to lose on\n" << board.text();
    board.cells[choice.cell] = robot;
    playEverything(board, robot, false, tally);
    return;
  }
  for (int cell : board.freeCells()) {
    GameBoard next = board;
    next.cells[cell] = otherMark(robot);
    playEverything(next, robot, true, tally);
  }
}

TEST(Minimax, NeverLosesAgainstEverySequenceOfOpponentMoves) {
  for (Mark robot : {Mark::kCross, Mark::kCircle}) {
    for (bool robot_first : {true, false}) {
      Tally tally;
      playEverything(GameBoard{}, robot, robot_first, tally);
      std::printf("robot %s, %s first: %d games, %d won, %d drawn, %d lost\n", markName(robot),
                  robot_first ? "robot" : "opponent", tally.games, tally.robot_wins, tally.draws,
                  tally.losses);
      EXPECT_EQ(tally.losses, 0);
      EXPECT_GT(tally.robot_wins, 0);  // it punishes mistakes
      EXPECT_GT(tally.draws, 0);       // and the opponent's best play draws
    }
  }
}

TEST(Minimax, TheEmptyBoardIsADrawAndPerfectPlayersDraw) {
  EXPECT_EQ(minimaxValue(GameBoard{}, Mark::kCross, Mark::kCross), 0);
  GameBoard board;
  Mark turn = Mark::kCross;
  while (!board.over()) {
    board.cells[minimaxMove(board, turn).cell] = turn;
    turn = otherMark(turn);
  }
  EXPECT_EQ(board.winner(), Mark::kEmpty) << board.text();
}

TEST(Minimax, TakesTheFastestWinAndBlocksTheOpponent) {
  // o can win at once in cell 3 (0-based 2), or later elsewhere.
  const GameBoard win_now = boardOf("oo-xx-x--");
  const MinimaxChoice win = minimaxMove(win_now, Mark::kCircle);
  EXPECT_EQ(win.cell, 2);
  EXPECT_EQ(win.value, 9);  // +10, one move away
  // x threatens the middle row: o must block at cell 6 (0-based 5).
  const GameBoard threat = boardOf("o--xx----");
  EXPECT_EQ(minimaxMove(threat, Mark::kCircle).cell, 5);
  // A win in one beats a win in three: the value says how soon.
  EXPECT_GT(minimaxValue(boardOf("xx-oo----"), Mark::kCross, Mark::kCross),
            minimaxValue(boardOf("x---o----"), Mark::kCross, Mark::kCross));
  // A lost position: the opponent has two threats; losing later scores higher than at once.
  EXPECT_EQ(minimaxValue(boardOf("xx-x-o-o-"), Mark::kCircle, Mark::kCross), -9);
  EXPECT_EQ(minimaxValue(boardOf("xx-x-o-o-"), Mark::kCircle, Mark::kCircle), -8);
}

TEST(Minimax, ScriptCellsAreCheckedAndNamed) {
  EXPECT_EQ(parseCellScript("1,5,9"), (std::vector<int>{0, 4, 8}));
  auto message = [](const std::string& spec) {
    try {
      makeMoveChooser(spec, 1);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("script:1,2,x").find("'x' is not a cell"), std::string::npos) << message("script:1,2,x");
  EXPECT_NE(message("script:0").find("'0' is not a cell"), std::string::npos);
  EXPECT_NE(message("script:10").find("'10' is not a cell"), std::string::npos);
  EXPECT_NE(message("script:3,3").find("cell 3 comes twice"), std::string::npos);
  EXPECT_NE(message("script:").find("no cells"), std::string::npos);
  EXPECT_NE(message("clever").find("--opponent clever"), std::string::npos);

  auto script = makeMoveChooser("script:5,1", 1);
  GameBoard board;
  board.cells[0] = Mark::kCircle;
  EXPECT_EQ(script->choose(board, Mark::kCross), 4);
  try {
    script->choose(board, Mark::kCross);
    ADD_FAILURE() << "a taken cell was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cell 1 is already taken"), std::string::npos) << e.what();
  }
  EXPECT_THROW(script->choose(GameBoard{}, Mark::kCross), std::runtime_error);  // the script has ended
}

TEST(Minimax, RandomAndPerfectChoosersPlayFreeCellsAndTheSameSeedRepeats) {
  for (const char* name : {"random", "perfect"}) {
    auto a = makeMoveChooser(name, 3), b = makeMoveChooser(name, 3);
    GameBoard board;
    Mark turn = Mark::kCross;
    while (!board.over()) {
      const int cell = a->choose(board, turn);
      EXPECT_EQ(b->choose(board, turn), cell);
      ASSERT_TRUE(board.isFree(cell));
      board.cells[cell] = turn;
      turn = otherMark(turn);
    }
    if (std::string(name) == "perfect") {
      EXPECT_EQ(board.winner(), Mark::kEmpty);
    }
  }
  // The perfect chooser never loses to minimax either.
  auto perfect = makeMoveChooser("perfect", 5);
  GameBoard board;
  Mark turn = Mark::kCross;
  while (!board.over()) {
    board.cells[turn == Mark::kCross ? perfect->choose(board, turn) : minimaxMove(board, turn).cell] = turn;
    turn = otherMark(turn);
  }
  EXPECT_EQ(board.winner(), Mark::kEmpty);
}

}  // namespace
}  // namespace baxter
