// Tic-tac-toe (the thesis's section 9): the board state, who has won, the
// robot's move by minimax over the full game tree (Algorithm 6), and the
// ways a simulated opponent chooses its cell.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace baxter {

// What a cell holds.
enum class Mark { kEmpty, kCross, kCircle };

// "x", "o" or "-".
const char* markName(Mark mark);
// The other player's mark (kEmpty stays kEmpty).
Mark otherMark(Mark mark);

// The number of cells; cell 0 is the top-left one, 8 the bottom-right, row
// by row as seen in the front view (people number them 1 to 9).
constexpr int kBoardCells = 9;

// The marks on the nine cells.
struct GameBoard {
  std::array<Mark, kBoardCells> cells{};

  bool isFree(int cell) const { return cell >= 0 && cell < kBoardCells && cells[cell] == Mark::kEmpty; }
  std::vector<int> freeCells() const;
  bool full() const { return freeCells().empty(); }
  // The mark that fills a row, a column or a diagonal; kEmpty when none does.
  Mark winner() const;
  bool over() const { return winner() != Mark::kEmpty || full(); }
  // Three lines such as "x|-|o", for terminals and logs.
  std::string text() const;
};

// The minimax value of a position for player, with to_move to play: the
// thesis's +10 (player wins), -10 (player loses) and 0 (draw), one point
// closer to 0 for every move before the end, so that faster wins and slower
// losses score higher.
int minimaxValue(const GameBoard& board, Mark player, Mark to_move);

// The cell that minimax chooses for player to play next (its value as
// minimaxValue); ties go to the lowest cell. -1 when the game is over.
struct MinimaxChoice {
  int cell = -1;
  int value = 0;
};
MinimaxChoice minimaxMove(const GameBoard& board, Mark player);

// Every cell of equal best minimax value for player.
std::vector<int> minimaxMoves(const GameBoard& board, Mark player);

// How a simulated opponent chooses its cell.
class MoveChooser {
 public:
  virtual ~MoveChooser() = default;
  // The cell (0-8) for own to play on board. Throws std::runtime_error when
  // it has none to give (a scripted cell already taken, a script too short).
  virtual int choose(const GameBoard& board, Mark own) = 0;
  // "random", "perfect" or "script:1,5,9".
  virtual std::string name() const = 0;
};

// A chooser from its command-line name: "random" (any free cell), "perfect"
// (minimax, a random one of the equally good cells) or "script:C1,C2,..."
// (the cells in turn, numbered 1-9). Throws std::runtime_error naming the
// bad value.
std::unique_ptr<MoveChooser> makeMoveChooser(const std::string& spec, std::uint64_t seed);

// The cells (0-8) of a script's text "1,5,9"; throws naming the bad value.
std::vector<int> parseCellScript(const std::string& text);

}  // namespace baxter
