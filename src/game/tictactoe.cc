#include "game/tictactoe.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace baxter {

const char* markName(Mark mark) {
  switch (mark) {
    case Mark::kCross:
      return "x";
    case Mark::kCircle:
      return "o";
    case Mark::kEmpty:
      break;
  }
  return "-";
}

Mark otherMark(Mark mark) {
  if (mark == Mark::kCross) return Mark::kCircle;
  if (mark == Mark::kCircle) return Mark::kCross;
  return Mark::kEmpty;
}

std::vector<int> GameBoard::freeCells() const {
  std::vector<int> free;
  for (int c = 0; c < kBoardCells; ++c) {
    if (cells[c] == Mark::kEmpty) free.push_back(c);
  }
  return free;
}

Mark GameBoard::winner() const {
  static constexpr int kLines[8][3] = {{0, 1, 2}, {3, 4, 5}, {6, 7, 8}, {0, 3, 6},
                                       {1, 4, 7}, {2, 5, 8}, {0, 4, 8}, {2, 4, 6}};
  for (const auto& line : kLines) {
    const Mark m = cells[line[0]];
    if (m != Mark::kEmpty && cells[line[1]] == m && cells[line[2]] == m) return m;
  }
  return Mark::kEmpty;
}

std::string GameBoard::text() const {
  std::string out;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      out += markName(cells[3 * r + c]);
      if (c < 2) out += '|';
    }
    out += '\n';
  }
  return out;
}

namespace {

// Minimax with a table of the values already found: the value of a position
// does not depend on how it was reached, since it counts moves from here.
class Minimax {
 public:
  explicit Minimax(Mark player) : player_(player), table_(kPositions * 2, kUnknown) {}

  int value(GameBoard& board, Mark to_move) {
    const int key = code(board) * 2 + (to_move == Mark::kCross ? 0 : 1);
    if (table_[key] != kUnknown) return table_[key];
    int result;
    const Mark winner = board.winner();
    if (winner != Mark::kEmpty) {
      result = winner == player_ ? 10 : -10;
    } else if (board.full()) {
      result = 0;
    } else {
      const bool maximising = to_move == player_;
      result = maximising ? -1000 : 1000;
      for (int c = 0; c < kBoardCells; ++c) {
        if (board.cells[c] != Mark::kEmpty) continue;
        board.cells[c] = to_move;
        const int v = closerToZero(value(board, otherMark(to_move)));
        board.cells[c] = Mark::kEmpty;
        result = maximising ? std::max(result, v) : std::min(result, v);
      }
    }
    table_[key] = static_cast<signed char>(result);
    return result;
  }

  // The value of playing cell c, seen from before the move.
  int valueOfMove(GameBoard& board, int c) {
    board.cells[c] = player_;
    const int v = closerToZero(value(board, otherMark(player_)));
    board.cells[c] = Mark::kEmpty;
    return v;
  }

 private:
  static constexpr int kPositions = 19683;  // 3^9
  static constexpr signed char kUnknown = 127;
  static int closerToZero(int v) { return v > 0 ? v - 1 : v < 0 ? v + 1 : 0; }
  static int code(const GameBoard& board) {
    int k = 0;
    for (Mark m : board.cells) k = 3 * k + static_cast<int>(m);
    return k;
  }
  Mark player_;
  std::vector<signed char> table_;
};

void requirePlayer(Mark player) {
  if (player == Mark::kEmpty) throw std::invalid_argument("minimax: the player must be x or o");
}

}  // namespace

int minimaxValue(const GameBoard& board, Mark player, Mark to_move) {
  requirePlayer(player);
  GameBoard copy = board;
  return Minimax(player).value(copy, to_move);
}

namespace {

// The equally best cells and their value.
std::vector<int> bestMoves(const GameBoard& board, Mark player, int& best_value) {
  requirePlayer(player);
  best_value = 0;
  if (board.over()) return {};
  Minimax minimax(player);
  GameBoard copy = board;
  std::vector<int> best;
  best_value = -1000;
  for (int c : board.freeCells()) {
    const int v = minimax.valueOfMove(copy, c);
    if (v > best_value) {
      best_value = v;
      best.clear();
    }
    if (v == best_value) best.push_back(c);
  }
  return best;
}

}  // namespace

std::vector<int> minimaxMoves(const GameBoard& board, Mark player) {
  int value = 0;
  return bestMoves(board, player, value);
}

MinimaxChoice minimaxMove(const GameBoard& board, Mark player) {
  int value = 0;
  const std::vector<int> best = bestMoves(board, player, value);
  if (best.empty()) return {};
  return {best.front(), value};
}

std::vector<int> parseCellScript(const std::string& text) {
  std::vector<int> cells;
  std::stringstream in(text);
  std::string item;
  auto fail = [&](const std::string& what) {
    return std::runtime_error("--opponent script:" + text + ": " + what +
                              " (cells 1-9, 1 top-left to 9 bottom-right, e.g. script:1,5,9)");
  };
  if (text.empty()) throw fail("no cells given");
  while (std::getline(in, item, ',')) {
    if (item.size() != 1 || item[0] < '1' || item[0] > '9') throw fail("'" + item + "' is not a cell");
    const int cell = item[0] - '1';
    if (std::find(cells.begin(), cells.end(), cell) != cells.end()) {
      throw fail("cell " + item + " comes twice");
    }
    cells.push_back(cell);
  }
  if (!text.empty() && text.back() == ',') throw fail("'' is not a cell");
  if (cells.size() > 5) throw fail("a player makes at most 5 moves");
  return cells;
}

namespace {

class RandomChooser : public MoveChooser {
 public:
  explicit RandomChooser(std::uint64_t seed) : rng_(seed) {}
  int choose(const GameBoard& board, Mark) override {
    const std::vector<int> free = board.freeCells();
    if (free.empty()) throw std::runtime_error("random opponent: no free cell left");
    return free[std::uniform_int_distribution<size_t>(0, free.size() - 1)(rng_)];
  }
  std::string name() const override { return "random"; }

 private:
  std::mt19937_64 rng_;
};

class PerfectChooser : public MoveChooser {
 public:
  explicit PerfectChooser(std::uint64_t seed) : rng_(seed) {}
  int choose(const GameBoard& board, Mark own) override {
    const std::vector<int> best = minimaxMoves(board, own);
    if (best.empty()) throw std::runtime_error("perfect opponent: no free cell left");
    return best[std::uniform_int_distribution<size_t>(0, best.size() - 1)(rng_)];
  }
  std::string name() const override { return "perfect"; }

 private:
  std::mt19937_64 rng_;
};

class ScriptChooser : public MoveChooser {
 public:
  ScriptChooser(std::string text, std::vector<int> cells)
      : text_(std::move(text)), cells_(std::move(cells)) {}
  int choose(const GameBoard& board, Mark) override {
    if (next_ >= cells_.size()) {
      throw std::runtime_error("--opponent script:" + text_ + ": the script ends before the game (move " +
                               std::to_string(next_ + 1) + " of the person is missing)");
    }
    const int cell = cells_[next_++];
    if (!board.isFree(cell)) {
      throw std::runtime_error("--opponent script:" + text_ + ": cell " + std::to_string(cell + 1) +
                               " is already taken (by " + markName(board.cells[cell]) + ")");
    }
    return cell;
  }
  std::string name() const override { return "script:" + text_; }

 private:
  std::string text_;
  std::vector<int> cells_;
  size_t next_ = 0;
};

}  // namespace

std::unique_ptr<MoveChooser> makeMoveChooser(const std::string& spec, std::uint64_t seed) {
  if (spec == "random") return std::make_unique<RandomChooser>(seed);
  if (spec == "perfect") return std::make_unique<PerfectChooser>(seed);
  if (spec.rfind("script:", 0) == 0) {
    const std::string text = spec.substr(7);
    return std::make_unique<ScriptChooser>(text, parseCellScript(text));
  }
  throw std::runtime_error("--opponent " + spec +
                           ": give random, perfect or script:CELLS (e.g. script:1,5,9)");
}

}  // namespace baxter
