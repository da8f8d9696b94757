// Move detection (the thesis's section 9.4) on the twin's camera pictures:
// seeded hand-drawn crosses and circles of the simulated person, with the
// sheet moved between the two pictures; marks too faint or too small are
// refused with a reason.
#include <gtest/gtest.h>

#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "game/move_detection.h"
#include "game/simulated_person.h"
#include "mujoco_twin.h"
#include "vision/sheet_estimation.h"

namespace baxter {
namespace {

// The grey front view of the sheet from one estimate of its pose.
cv::Mat frontViewOf(MujocoTwin& twin, const FrontView& view = {}) {
  const ArmChain camera = twin.scene().robot().armChain("base", "left_hand_camera");
  const SheetEstimate estimate = estimateSheetPose(twin, camera, twin.config().scene.sheet);
  return warpToFrontView(estimate.last_frame.image, estimate.dot_pixels, view);
}

// The board's four lines as a felt pen leaves them (2 mm), straight into the paper.
void inkBoard(MujocoTwin& twin, const TicTacToeBoard& board) {
  HandDrawnMark lines;
  lines.stroke_width = 0.002;
  for (const Stroke& stroke : boardShape(board)) lines.strokes.push_back(stroke.points);
  twin.addInk(handDrawnMarkMask(lines, twin));
}

TEST(MoveDetection, CellOfASheetPointFollowsTheBoardRowByRow) {
  TicTacToeBoard board;
  board.centre = Eigen::Vector2d(0.01, -0.02);
  for (int cell = 0; cell < kBoardCells; ++cell) {
    EXPECT_EQ(boardCellAt(board, board.cellCentre(cell / 3, cell % 3)), cell);
  }
  EXPECT_EQ(boardCellAt(board, board.centre + Eigen::Vector2d(-0.074, -0.074)), 0);
  EXPECT_EQ(boardCellAt(board, board.centre + Eigen::Vector2d(0.074, -0.074)), 2);
  EXPECT_EQ(boardCellAt(board, board.centre + Eigen::Vector2d(-0.074, 0.074)), 6);
  EXPECT_EQ(boardCellAt(board, board.centre + Eigen::Vector2d(0.08, 0.0)), -1);
  const FrontView view;
  const Eigen::Vector2d p(0.03, -0.04);
  EXPECT_LT((frontViewToSheet(view, view.pixel(p)) - p).norm(), 1e-12);
}

TEST(MoveDetection, TheTwinsSheetMovesInItsPlaneAndTheCameraEstimateFollowsIt) {
  MujocoTwin twin(TwinConfig{});
  const Eigen::Isometry3d before = twin.trueSheetPose();
  const Eigen::Vector2d shift(0.008, -0.006);
  const double rotation = 0.03;
  twin.moveSheetInPlane(shift, rotation);
  const Eigen::Isometry3d after = twin.trueSheetPose();
  EXPECT_LT((after.translation() - before * Eigen::Vector3d(shift.x(), shift.y(), 0)).norm(), 1e-12);
  EXPECT_NEAR(Eigen::AngleAxisd(before.linear().transpose() * after.linear()).angle(), rotation, 1e-9);
  EXPECT_NEAR((before.linear().transpose() * after.linear()).col(2).z(), 1.0, 1e-12);  // still in its plane
  const ArmChain camera = twin.scene().robot().armChain("base", "left_hand_camera");
  const SheetEstimate estimate = estimateSheetPose(twin, camera, twin.config().scene.sheet);
  EXPECT_LT((estimate.rMo.translation() - after.translation()).norm(), 0.002);
  EXPECT_LT(Eigen::AngleAxisd(estimate.rMo.linear().transpose() * after.linear()).angle(), 0.005);
  // Ink added by hand lands in the truth image and on the paper the camera sees.
  HandDrawnMark dot;
  dot.stroke_width = 0.005;
  dot.strokes = {{Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(0.02, 0.0)}};
  twin.addInk(handDrawnMarkMask(dot, twin));
  const cv::Point2d pixel = twin.scene().paperPixel(Eigen::Vector2d(0.01, 0.0));
  EXPECT_EQ(twin.inkImage().at<unsigned char>(cvRound(pixel.y), cvRound(pixel.x)), 255);
  EXPECT_LT(frontViewOf(twin).at<unsigned char>(FrontView{}.pixel(Eigen::Vector2d(0.01, 0.0))), 100);
}

TEST(MoveDetection, FindsACircleOnSyntheticFrontViews) {
  const FrontView view;
  const TicTacToeBoard board;
  cv::Mat before(view.size(), CV_8UC1, cv::Scalar(230));
  cv::Mat after = before.clone();
  const cv::Point2d centre = view.pixel(board.cellCentre(2, 1));
  cv::circle(after, centre, 26, cv::Scalar(30), 7);
  const MoveDetection d = detectMove(before, after, view, board, GameBoard{});
  ASSERT_EQ(d.status, MoveDetectionStatus::kFound) << d.message;
  EXPECT_EQ(d.cell, 7);
  EXPECT_NEAR(d.centroid_px.x, centre.x, 2.0);
  EXPECT_NEAR(d.centroid_px.y, centre.y, 2.0);
  GameBoard taken;
  taken.cells[7] = Mark::kCross;
  EXPECT_EQ(detectMove(before, after, view, board, taken).status, MoveDetectionStatus::kCellTaken);
  EXPECT_EQ(detectMove(before, before, view, board, taken).status, MoveDetectionStatus::kNothing);
  // A circle over four cells, and one in a cell but with outlines beyond the band.
  cv::Mat across = before.clone();
  cv::circle(across, view.pixel(board.centre + Eigen::Vector2d(0.025, 0.025)), 60, cv::Scalar(30), 7);
  const MoveDetection wide = detectMove(before, across, view, board, GameBoard{});
  EXPECT_EQ(wide.status, MoveDetectionStatus::kTooLarge) << wide.message;
  EXPECT_NE(wide.message.find("more than one cell"), std::string::npos) << wide.message;
  cv::Mat big = before.clone();
  cv::circle(big, centre, 40, cv::Scalar(30), 3);
  const MoveDetection large = detectMove(before, big, view, board, GameBoard{});
  EXPECT_EQ(large.status, MoveDetectionStatus::kTooLarge) << large.message;
}

// 50 seeded hand-drawn marks, crosses and circles alternately, on six
// sheets (nine cells each, in a random order), the sheet moved before each
// mark: at least 98 % land in their own cell.
TEST(MoveDetection, FindsTheCellOfAtLeast98PercentOf50SeededMarks) {
  constexpr int kMarks = 50;
  int found = 0, tried = 0;
  std::vector<std::string> misses;
  const TicTacToeBoard board;
  for (int sheet = 0; tried < kMarks; ++sheet) {
    TwinConfig config;
    config.seed = 100 + sheet;
    MujocoTwin twin(config);
    inkBoard(twin, board);
    SimulatedPersonConfig person_config;
    SimulatedPerson person(twin, board, makeMoveChooser("random", config.seed), person_config, config.seed);
    std::mt19937_64 rng(config.seed);
    std::vector<int> cells{0, 1, 2, 3, 4, 5, 6, 7, 8};
    std::shuffle(cells.begin(), cells.end(), rng);
    GameBoard state;
    cv::Mat before = frontViewOf(twin);
    for (int cell : cells) {
      if (tried == kMarks) break;
      const Mark mark = tried % 2 == 0 ? Mark::kCross : Mark::kCircle;
      person.moveSheet();
      const HandDrawnMark& drawn = person.drawMark(cell, mark);
      const cv::Mat after = frontViewOf(twin);
      const MoveDetection d = detectMove(before, after, FrontView{}, board, state);
      ++tried;
      if (d.status == MoveDetectionStatus::kFound && d.cell == cell) {
        ++found;
      } else {
        char text[200];
        std::snprintf(text, sizeof text,
                      "sheet %d: %s of %.0f mm, %.1f mm strokes in cell %d: %s, cell %d, %s", sheet,
                      markName(mark), drawn.size * 1000, drawn.stroke_width * 1000, cell + 1,
                      moveDetectionStatusName(d.status), d.cell + 1, d.message.c_str());
        misses.push_back(text);
        const std::string file =
            ::testing::TempDir() + "move_detection_miss_" + std::to_string(tried) + ".png";
        cv::imwrite(file, detectionPicture(after, d));
      }
      std::printf("mark %2d: %s %4.1f mm, strokes %.1f mm, cell %d -> %s cell %d, outline %.0f px\n", tried,
                  markName(mark), drawn.size * 1000, drawn.stroke_width * 1000, cell + 1,
                  moveDetectionStatusName(d.status), d.cell + 1, d.contour_area_px);
      state.cells[cell] = mark;
      before = after;
    }
  }
  for (const std::string& miss : misses) std::printf("missed: %s\n", miss.c_str());
  const double rate = static_cast<double>(found) / tried;
  std::printf("detection rate: %d of %d marks (%.0f %%)\n", found, tried, rate * 100);
  RecordProperty("detection_rate", std::to_string(rate));
  EXPECT_GE(rate, 0.98);
}

TEST(MoveDetection, RefusesAFaintMarkAndATinyMarkWithAReason) {
  TwinConfig config;
  config.seed = 7;
  MujocoTwin twin(config);
  const TicTacToeBoard board;
  inkBoard(twin, board);
  SimulatedPersonConfig faint;
  faint.darkness = 0.3;
  SimulatedPerson pencil(twin, board, makeMoveChooser("random", 1), faint, 1);
  const cv::Mat before = frontViewOf(twin);
  pencil.drawMark(4, Mark::kCircle);
  const cv::Mat after_faint = frontViewOf(twin);
  const MoveDetection light = detectMove(before, after_faint, FrontView{}, board, GameBoard{});
  EXPECT_EQ(light.status, MoveDetectionStatus::kTooFaint) << light.message;
  EXPECT_NE(light.message.find("faint"), std::string::npos) << light.message;

  SimulatedPersonConfig tiny;
  tiny.min_size = tiny.max_size = 0.2;
  tiny.min_stroke_width = tiny.max_stroke_width = 0.002;
  SimulatedPerson small_hand(twin, board, makeMoveChooser("random", 2), tiny, 2);
  small_hand.drawMark(0, Mark::kCross);
  const cv::Mat after_tiny = frontViewOf(twin);
  const MoveDetection small = detectMove(after_faint, after_tiny, FrontView{}, board, GameBoard{});
  EXPECT_EQ(small.status, MoveDetectionStatus::kTooSmall) << small.message;
  EXPECT_NE(small.message.find("small"), std::string::npos) << small.message;
}

}  // namespace
}  // namespace baxter
