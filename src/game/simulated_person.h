// The game's simulated person: chooses a cell (at random, by minimax or
// from a script), draws a cross or a circle into it by hand (thick, seeded,
// a little irregular strokes of random size and place inside the cell)
// straight into a simulation's paper, and may move the sheet a little as
// one who takes it to draw and puts it back. It knows the simulation only
// through SheetInk (src/backend/sheet_ink.h), which the twin implements.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <random>
#include <vector>

#include "backend/sheet_ink.h"
#include "game/game_session.h"
#include "game/tictactoe.h"
#include "planning/shapes.h"

namespace baxter {

struct SimulatedPersonConfig {
  double min_size = 0.5;  // of the cell's side, the mark's nominal width
  double max_size = 0.66;
  double min_stroke_width = 0.003;  // m: a thick felt pen, as the thesis asks of players
  double max_stroke_width = 0.005;  // m
  double margin = 0.003;            // m, between the mark's ink and the board's lines
  double darkness = 1.0;            // 1 full ink, lower lighter (a pencil)
  // After a mark was not taken the person goes over it again this much
  // thicker, in full ink.
  double retry_width_gain = 1.6;
  // Between turns the sheet may come back shifted and turned a little.
  double sheet_move_probability = 0.5;
  double max_sheet_shift = 0.01;      // m, along each sheet axis
  double max_sheet_rotation = 0.035;  // rad (2 degrees)
};

// One mark as a person drew it: its pen paths on the sheet (m).
struct HandDrawnMark {
  Mark mark = Mark::kCross;
  int cell = -1;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // m, sheet frame
  double size = 0.0;                                 // m, nominal width
  double stroke_width = 0.0;                         // m
  std::vector<std::vector<Eigen::Vector2d>> strokes;
};

// A hand-drawn mark in a cell, seeded by rng.
HandDrawnMark handDrawnMark(const TicTacToeBoard& board, int cell, Mark mark,
                            const SimulatedPersonConfig& config, std::mt19937_64& rng);

// The mark as ink on the sheet's paper (8-bit, SheetInk::inkImageSize(),
// 255 full ink).
cv::Mat handDrawnMarkMask(const HandDrawnMark& mark, const SheetInk& sheet, double darkness = 1.0,
                          double width_scale = 1.0);

class SimulatedPerson : public Opponent {
 public:
  SimulatedPerson(SheetInk& sheet, const TicTacToeBoard& board, std::unique_ptr<MoveChooser> chooser,
                  const SimulatedPersonConfig& config, std::uint64_t seed);

  // The first attempt: maybe moves the sheet, chooses a cell and draws the
  // mark in it; a later one goes over the last mark again, thicker.
  void waitForMove(const MoveRequest& request) override;

  // Draws a mark into the sheet's paper (also used by the tests).
  const HandDrawnMark& drawMark(int cell, Mark mark);
  // Moves the sheet by a random shift and rotation within the limits.
  void moveSheet();

  const std::vector<HandDrawnMark>& marks() const { return marks_; }
  const MoveChooser& chooser() const { return *chooser_; }

 private:
  SheetInk& sheet_;
  TicTacToeBoard board_;
  std::unique_ptr<MoveChooser> chooser_;
  SimulatedPersonConfig config_;
  std::mt19937_64 rng_;
  std::vector<HandDrawnMark> marks_;
};

}  // namespace baxter
