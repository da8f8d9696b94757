// Judging drawings: identical, shifted, half-drawn and scribbled drawings
// against the expected one, and the whole camera path on a twin picture.
#include <gtest/gtest.h>

#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include <opencv2/ximgproc.hpp>

#include "evaluation/drawing_evaluation.h"
#include "mujoco_twin.h"
#include "vision/sheet_estimation.h"

namespace baxter {
namespace {

std::vector<Eigen::Vector2d> circlePath(const Eigen::Vector2d& centre, double radius, double from,
                                        double to) {
  std::vector<Eigen::Vector2d> path;
  for (double a = from; a <= to + 1e-9; a += 0.01)
    path.emplace_back(centre + radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
  return path;
}

SheetPolylines rectangle(double w, double h, const Eigen::Vector2d& offset = Eigen::Vector2d::Zero()) {
  std::vector<Eigen::Vector2d> path;
  const Eigen::Vector2d corners[] = {
      {-w / 2, -h / 2}, {w / 2, -h / 2}, {w / 2, h / 2}, {-w / 2, h / 2}, {-w / 2, -h / 2}};
  for (int i = 0; i < 4; ++i) {
    for (int s = 0; s < 100; ++s)
      path.push_back(offset + corners[i] + (corners[i + 1] - corners[i]) * s / 100.0);
  }
  path.push_back(offset + corners[4]);
  return {path};
}

// centreLineOf thins only the ink's bounding box: the line must be the one
// the whole image's thinning gives, for ink anywhere, up to the image's
// edges, and for none.
TEST(Evaluation, TheCentreLineOfTheInksBoxIsTheWholeImagesCentreLine) {
  std::mt19937 random(7);
  std::uniform_int_distribution<int> x(-20, 780), y(-20, 560), width(1, 9);
  for (int trial = 0; trial < 12; ++trial) {
    cv::Mat ink = cv::Mat::zeros(540, 760, CV_8UC1);
    for (int k = 0; k < trial; ++k) {
      cv::line(ink, {x(random), y(random)}, {x(random), y(random)}, cv::Scalar(255), width(random));
      cv::circle(ink, {x(random), y(random)}, 5 + width(random) * 6, cv::Scalar(255), width(random));
    }
    if (trial == 11) {  // along the edges
      ink.row(0).setTo(255);
      ink.col(759).setTo(255);
    }
    cv::Mat whole;
    cv::ximgproc::thinning(ink, whole, cv::ximgproc::THINNING_GUOHALL);
    const cv::Mat boxed = centreLineOf(ink);
    ASSERT_EQ(boxed.size(), ink.size());
    EXPECT_EQ(cv::countNonZero(boxed != whole), 0) << "trial " << trial;
    if (trial > 0) {
      EXPECT_GT(cv::countNonZero(boxed), 0);
    }
  }
}

TEST(Evaluation, IdenticalDrawingsScoreZero) {
  const FrontView view;
  const DrawingImage expected = pathImage(rectangle(0.3, 0.15), view);
  const DrawingComparison c = compareDrawings(expected, expected, view);
  EXPECT_DOUBLE_EQ(c.match, 0.0);
  EXPECT_DOUBLE_EQ(c.chamfer_mm, 0.0);
  EXPECT_DOUBLE_EQ(c.p95_distance_mm, 0.0);
  EXPECT_DOUBLE_EQ(c.coverage, 1.0);
  EXPECT_DOUBLE_EQ(c.spurious_ink, 0.0);
}

TEST(Evaluation, AThreeMillimetreShiftGivesAboutThreeMillimetresOfChamfer) {
  const FrontView view;
  SheetPolylines lines, shifted;
  for (double y : {-0.08, 0.0, 0.08}) {
    std::vector<Eigen::Vector2d> line, moved;
    for (double x = -0.15; x <= 0.15; x += 0.001) {
      line.emplace_back(x, y);
      moved.emplace_back(x, y + 0.003);
    }
    lines.push_back(line);
    shifted.push_back(moved);
  }
  const DrawingComparison c = compareDrawings(pathImage(lines, view), pathImage(shifted, view), view);
  std::cout << "3 mm shift: chamfer " << c.chamfer_mm << " mm, p95 " << c.p95_distance_mm << " mm, coverage "
            << c.coverage << ", spurious " << c.spurious_ink << ", match " << c.match << "\n";
  EXPECT_NEAR(c.chamfer_mm, 3.0, 0.15);
  EXPECT_NEAR(c.p95_distance_mm, 3.0, 0.3);
  EXPECT_LT(c.coverage, 0.05);  // 3 mm is beyond the 1.5 mm tolerance
  EXPECT_GT(c.spurious_ink, 0.95);
}

TEST(Evaluation, HalfOfAShapeDrawnCoversAboutHalf) {
  const FrontView view;
  const DrawingImage expected = pathImage({circlePath({0, 0}, 0.05, 0, 2 * M_PI)}, view);
  const DrawingImage half = pathImage({circlePath({0, 0}, 0.05, 0, M_PI)}, view);
  const DrawingComparison c = compareDrawings(expected, half, view);
  std::cout << "half a circle: coverage " << c.coverage << ", spurious " << c.spurious_ink << ", chamfer "
            << c.chamfer_mm << " mm\n";
  EXPECT_NEAR(c.coverage, 0.5, 0.03);
  EXPECT_LT(c.spurious_ink, 0.01);
}

TEST(Evaluation, AScribbleOverTheSheetIsSpuriousInkWhateverMatchShapesSays) {
  const FrontView view;
  // The expected drawing: a rectangle over most of the zone; the "drawing":
  // a dense hatch over the same rectangle, with the same centre, extent
  // and symmetry, which Hu moments barely tell from the outline.
  const DrawingImage expected = pathImage(rectangle(0.34, 0.22), view);
  SheetPolylines hatch;
  for (double x = -0.17; x <= 0.17 + 1e-9; x += 0.02) hatch.push_back({{x, -0.11}, {x, 0.11}});
  for (double y = -0.11; y <= 0.11 + 1e-9; y += 0.02) hatch.push_back({{-0.17, y}, {0.17, y}});
  const DrawingImage scribble = pathImage(hatch, view);
  const DrawingComparison c = compareDrawings(expected, scribble, view);
  const DrawingComparison fair =
      compareDrawings(expected, pathImage(rectangle(0.34, 0.22, {0.004, 0.0}), view), view);
  std::cout << "hatch over the rectangle: match " << c.match << " (a rectangle drawn 4 mm off: " << fair.match
            << "), spurious " << c.spurious_ink << ", coverage " << c.coverage << "\n";
  EXPECT_LT(c.match, 0.5) << "matchShapes calls the hatch a good match";
  EXPECT_GT(c.spurious_ink, 0.7) << "but most of its ink is nowhere near the rectangle";
}

TEST(Evaluation, EmptyDrawingsAreNotPerfect) {
  const FrontView view;
  const DrawingImage expected = pathImage(rectangle(0.3, 0.15), view);
  DrawingImage nothing{cv::Mat::zeros(view.size(), CV_8UC1), cv::Mat::zeros(view.size(), CV_8UC1), cv::Mat()};
  const DrawingComparison c = compareDrawings(expected, nothing, view);
  EXPECT_EQ(c.coverage, 0.0);
  EXPECT_TRUE(std::isinf(c.chamfer_mm));
  EXPECT_TRUE(std::isinf(c.match));
}

TEST(Evaluation, TheCameraPictureOfAPaintedShapeMatchesItsPath) {
  // A circle and a rectangle painted into the twin's paper at 2 mm width,
  // photographed by the hand camera, warped and compared with their paths.
  MujocoTwin twin{TwinConfig{}};
  const SheetPolylines paths = {circlePath({0.05, 0.0}, 0.05, 0, 2 * M_PI), rectangle(0.3, 0.15)[0]};
  for (const auto& path : paths) {
    for (size_t i = 1; i < path.size(); ++i) {
      cv::line(twin.scene().paper(), twin.scene().paperPixel(path[i - 1]), twin.scene().paperPixel(path[i]),
               cv::Scalar(60, 25, 20), 8, cv::LINE_AA);  // 2 mm at 4 px/mm
    }
  }
  twin.scene().paperChanged();
  const SheetEstimate estimate = estimateSheetPose(
      twin, twin.scene().robot().armChain("base", "left_hand_camera"), twin.config().scene.sheet);
  const FrontView view = frontViewOf(twin.config().scene.sheet);
  const cv::Mat front = warpToFrontView(estimate.last_frame.image, estimate.dot_pixels, view);
  cv::imwrite(::testing::TempDir() + "/evaluation_front_view.png", front);
  const DrawingImage drawn = drawnImage(front, view);
  const DrawingComparison c = compareDrawings(pathImage(paths, view), drawn, view);
  std::cout << "painted circle and rectangle through the camera: chamfer " << c.chamfer_mm << " mm, p95 "
            << c.p95_distance_mm << " mm, coverage " << c.coverage << ", spurious " << c.spurious_ink
            << ", match " << c.match << "\n";
  EXPECT_LT(c.chamfer_mm, 0.6);
  EXPECT_GT(c.coverage, 0.97);
  EXPECT_LT(c.spurious_ink, 0.03);
}

}  // namespace
}  // namespace baxter
