// The game's simulated person on a sheet that is only SheetInk (no twin, no
// MuJoCo): it draws the chosen mark inside its cell, goes over it thicker
// when asked again, moves the sheet within its limits, and the same seed
// gives the same ink.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "backend/sheet_ink.h"
#include "game/simulated_person.h"

namespace baxter {
namespace {

// A sheet 0.3 m square at 4 px/mm, as the twin lays out its ink image.
class RecordedSheet : public SheetInk {
 public:
  static constexpr double kSide = 0.3;  // m
  cv::Size inkImageSize() const override {
    const int side = static_cast<int>(std::lround(kSide * inkPixelsPerMetre()));
    return {side, side};
  }
  double inkPixelsPerMetre() const override { return 4000.0; }
  cv::Point2d inkPixel(const Eigen::Vector2d& p) const override {
    return {(p.x() + kSide / 2) * inkPixelsPerMetre() - 0.5, (p.y() + kSide / 2) * inkPixelsPerMetre() - 0.5};
  }
  void addInk(const cv::Mat& mask) override { masks.push_back(mask.clone()); }
  void moveSheetInPlane(const Eigen::Vector2d& shift, double rotation) override {
    moves.push_back({shift.x(), shift.y(), rotation});
  }

  std::vector<cv::Mat> masks;
  std::vector<std::array<double, 3>> moves;
};

MoveRequest firstRequest() {
  MoveRequest request;
  request.mark = Mark::kCross;
  return request;
}

TEST(SimulatedPerson, DrawsTheChosenMarkInsideItsCell) {
  RecordedSheet sheet;
  const TicTacToeBoard board;
  SimulatedPersonConfig config;
  config.sheet_move_probability = 0.0;
  SimulatedPerson person(sheet, board, makeMoveChooser("script:3", 1), config, 5);
  person.waitForMove(firstRequest());
  ASSERT_EQ(person.marks().size(), 1u);
  EXPECT_EQ(person.marks()[0].cell, 2);
  ASSERT_EQ(sheet.masks.size(), 1u);
  const cv::Mat& mask = sheet.masks[0];
  ASSERT_EQ(mask.type(), CV_8UC1);
  ASSERT_EQ(mask.size(), sheet.inkImageSize());
  // Every drop of ink in the top-right cell.
  const Eigen::Vector2d centre = board.cellCentre(0, 2);
  const double half = board.cellSize() / 2;
  const cv::Point2d low = sheet.inkPixel(centre - Eigen::Vector2d(half, half));
  const cv::Point2d high = sheet.inkPixel(centre + Eigen::Vector2d(half, half));
  const cv::Rect ink = cv::boundingRect(mask);
  EXPECT_GT(ink.area(), 0);
  EXPECT_GE(ink.x, low.x);
  EXPECT_GE(ink.y, low.y);
  EXPECT_LE(ink.x + ink.width, high.x + 1);
  EXPECT_LE(ink.y + ink.height, high.y + 1);
  EXPECT_TRUE(sheet.moves.empty());
}

TEST(SimulatedPerson, AskedAgainGoesOverTheSameMarkThicker) {
  RecordedSheet sheet;
  SimulatedPersonConfig config;
  config.sheet_move_probability = 0.0;
  SimulatedPerson person(sheet, TicTacToeBoard{}, makeMoveChooser("script:5", 1), config, 7);
  person.waitForMove(firstRequest());
  MoveRequest again = firstRequest();
  again.attempt = 2;
  again.problem = "too faint";
  person.waitForMove(again);
  EXPECT_EQ(person.marks().size(), 1u);
  ASSERT_EQ(sheet.masks.size(), 2u);
  EXPECT_GT(cv::countNonZero(sheet.masks[1]), cv::countNonZero(sheet.masks[0]) * 1.3);
  // Over the first: it covers it.
  cv::Mat missed;
  cv::subtract(sheet.masks[0] > 127, sheet.masks[1] > 127, missed);
  EXPECT_LT(cv::countNonZero(missed), cv::countNonZero(sheet.masks[0] > 127) / 50);
}

TEST(SimulatedPerson, MovesTheSheetWithinItsLimits) {
  RecordedSheet sheet;
  SimulatedPersonConfig config;
  config.sheet_move_probability = 1.0;
  SimulatedPerson person(sheet, TicTacToeBoard{}, makeMoveChooser("random", 3), config, 3);
  for (int i = 0; i < 20; ++i) person.moveSheet();
  ASSERT_EQ(sheet.moves.size(), 20u);
  double largest_shift = 0.0;
  for (const auto& m : sheet.moves) {
    EXPECT_LE(std::abs(m[0]), config.max_sheet_shift);
    EXPECT_LE(std::abs(m[1]), config.max_sheet_shift);
    EXPECT_LE(std::abs(m[2]), config.max_sheet_rotation);
    largest_shift = std::max(largest_shift, std::abs(m[0]));
  }
  EXPECT_GT(largest_shift, 0.3 * config.max_sheet_shift);
}

TEST(SimulatedPerson, TheSameSeedGivesTheSameInk) {
  RecordedSheet a, b;
  SimulatedPerson first(a, TicTacToeBoard{}, makeMoveChooser("random", 9), SimulatedPersonConfig{}, 9);
  SimulatedPerson second(b, TicTacToeBoard{}, makeMoveChooser("random", 9), SimulatedPersonConfig{}, 9);
  first.waitForMove(firstRequest());
  second.waitForMove(firstRequest());
  ASSERT_EQ(a.masks.size(), 1u);
  ASSERT_EQ(b.masks.size(), 1u);
  EXPECT_EQ(cv::norm(a.masks[0], b.masks[0], cv::NORM_INF), 0.0);
  EXPECT_EQ(a.moves, b.moves);
}

}  // namespace
}  // namespace baxter
