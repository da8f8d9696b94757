// Breaks, landings, corners and overshoot along the strokes, on ink
// pictures whose defects are known by construction; the truth's front view
// of a sheet-coordinate ink image; a blank drawing failing its run.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "evaluation/stroke_breaks.h"
#include "report/metric_bounds.h"

namespace baxter {
namespace {

FrontView viewAt(double px_per_mm) {
  FrontView view;
  view.px_per_mm = px_per_mm;
  return view;
}

// Ink (255 on 0) of the polyline in the view, width_mm wide with square
// ends, leaving out gap_mm after every dash_mm along it (gap_mm 0: solid).
cv::Mat inkOf(const std::vector<Eigen::Vector2d>& path, const FrontView& view, double width_mm,
              double dash_mm = 0.0, double gap_mm = 0.0) {
  cv::Mat ink = cv::Mat::zeros(view.size(), CV_8UC1);
  const double half = width_mm / 2000;  // m
  double along = 0.0;                   // mm from the start
  const double step = 0.05;             // mm
  for (size_t i = 1; i < path.size(); ++i) {
    const Eigen::Vector2d a = path[i - 1], b = path[i];
    const double length = (b - a).norm() * 1000;
    const Eigen::Vector2d t = (b - a).normalized(), n(-t.y(), t.x());
    for (double s = 0; s < length; s += step, along += step) {
      if (gap_mm > 0 && std::fmod(along, dash_mm + gap_mm) >= dash_mm) continue;
      const Eigen::Vector2d p = a + t * (s / 1000), q = a + t * (std::min(length, s + step) / 1000);
      // Square on the line, and past its corners at a joint.
      std::vector<cv::Point> quad;
      for (const Eigen::Vector2d& c : {Eigen::Vector2d(p + n * half), Eigen::Vector2d(q + n * half),
                                       Eigen::Vector2d(q - n * half), Eigen::Vector2d(p - n * half)}) {
        const cv::Point2d f = view.pixel(c);
        quad.emplace_back(cvRound(f.x * 8), cvRound(f.y * 8));
      }
      cv::fillConvexPoly(ink, quad, cv::Scalar(255), cv::LINE_8, 3);
    }
    // A round joint, as a pen makes.
    const cv::Point2d j = view.pixel(b);
    cv::circle(ink, cv::Point(cvRound(j.x * 8), cvRound(j.y * 8)), cvRound(half * 1000 * view.px_per_mm * 8),
               cv::Scalar(255), cv::FILLED, cv::LINE_8, 3);
  }
  return ink;
}

const std::vector<Eigen::Vector2d> kLine = {{-0.05, 0.0}, {0.05, 0.0}};  // 100 mm

TEST(StrokeBreaks, ASolidLineHasNone) {
  const FrontView view = viewAt(4.0);
  const StrokeBreakSummary b = strokeBreaks({kLine}, inkOf(kLine, view, 1.0), view, 0.5);
  ASSERT_EQ(b.strokes.size(), 1u);
  EXPECT_NEAR(b.length_mm, 100.0, 0.5);
  EXPECT_EQ(b.breaks, 0);
  EXPECT_EQ(b.missing_mm, 0.0);
  EXPECT_EQ(b.corners, 0);
  EXPECT_LT(b.max_overshoot_mm, 0.5);
}

// A camera's front view of that ink at the view's scale: the ink drawn 8
// times finer, each pixel the mean of its area (as a camera's pixel sees
// the paper), then read as drawnImage reads a front view.
cv::Mat cameraInk(const std::vector<Eigen::Vector2d>& path, const FrontView& view, double width_mm,
                  double dash_mm, double gap_mm) {
  const FrontView fine = viewAt(view.px_per_mm * 8);
  cv::Mat paper;
  cv::bitwise_not(inkOf(path, fine, width_mm, dash_mm, gap_mm), paper);
  cv::Mat grey;
  cv::resize(paper, grey, view.size(), 0, 0, cv::INTER_AREA);
  return drawnImage(grey, view).ink;
}

// The case: 1 mm breaks every 5 mm, seen in the truth's front view
// at 4 px/mm and by a camera's front view at 1.5 px/mm (0.67 mm per pixel).
TEST(StrokeBreaks,
     OneMillimetreBreaksEveryFiveAreFoundByTheTruthAndByACameraAtTwoThirdsOfAMillimetrePerPixel) {
  for (const bool camera : {false, true}) {
    SCOPED_TRACE(camera ? "camera at 1.5 px/mm" : "truth at 4 px/mm");
    const FrontView view = viewAt(camera ? 1.5 : 4.0);
    const cv::Mat ink = camera ? cameraInk(kLine, view, 1.0, 4.0, 1.0) : inkOf(kLine, view, 1.0, 4.0, 1.0);
    const StrokeBreakSummary b = strokeBreaks({kLine}, ink, view, 0.5);
    // 100 mm of 4 mm dashes and 1 mm gaps: 20 gaps, the last at the very
    // end of the line.
    EXPECT_GE(b.breaks, 18);
    EXPECT_LE(b.breaks, 20);
    EXPECT_GT(b.missing_mm, 10.0);
    EXPECT_LT(b.missing_mm, 25.0);
    EXPECT_GT(b.longest_break_mm, 0.5);
    EXPECT_LT(b.longest_break_mm, 2.0);
    EXPECT_LT(1.0 - b.missing_fraction, 0.9);  // the stroke coverage falls well below a clean line's
  }
  // The same camera at 2/3 of a millimetre per pixel sees a solid line whole.
  const FrontView view = viewAt(1.5);
  EXPECT_EQ(strokeBreaks({kLine}, cameraInk(kLine, view, 1.0, 0.0, 0.0), view, 0.5).breaks, 0);
}

TEST(StrokeBreaks, AMissingLandingIsTheMissingStartOfTheStroke) {
  const FrontView view = viewAt(4.0);
  // Ink from 6 mm on only.
  const std::vector<Eigen::Vector2d> inked = {{-0.044, 0.0}, {0.05, 0.0}};
  const StrokeBreakSummary b = strokeBreaks({kLine}, inkOf(inked, view, 1.0), view, 0.5);
  EXPECT_EQ(b.breaks, 1);
  EXPECT_NEAR(b.landing_missing_mm, 5.5, 0.75);  // 6 mm less the ink's round cap
  EXPECT_NEAR(b.longest_break_mm, 5.5, 0.75);
}

TEST(StrokeBreaks, ACutCornerIsMeasuredFromTheCornerToTheInk) {
  const FrontView view = viewAt(4.0);
  const std::vector<Eigen::Vector2d> corner = {{-0.03, 0.02}, {0.0, -0.02}, {0.03, 0.02}};  // a sharp "^"
  // Drawn with the corner cut by a straight chord 5 mm below the apex
  // along each leg.
  const Eigen::Vector2d apex = corner[1];
  const Eigen::Vector2d in_a = apex + (corner[0] - apex).normalized() * 0.005;
  const Eigen::Vector2d in_b = apex + (corner[2] - apex).normalized() * 0.005;
  const cv::Mat sharp = inkOf(corner, view, 1.0);
  const cv::Mat cut = inkOf({corner[0], in_a, in_b, corner[2]}, view, 1.0);
  const StrokeBreakSummary s = strokeBreaks({corner}, sharp, view, 0.5);
  const StrokeBreakSummary c = strokeBreaks({corner}, cut, view, 0.5);
  ASSERT_EQ(s.corners, 1);
  ASSERT_EQ(c.corners, 1);
  EXPECT_LT(s.max_corner_distance_mm, 0.3);
  // The chord's distance from the apex (the legs' half angle is 36.9°,
  // 5 mm along each: 4 mm), less the ink's half width.
  EXPECT_NEAR(c.max_corner_distance_mm, 4.0 - 0.5, 0.4);
  EXPECT_NEAR(c.strokes[0].corners[0].x(), apex.x(), 0.0005);
  EXPECT_NEAR(c.strokes[0].corners[0].y(), apex.y(), 0.0005);
}

TEST(StrokeBreaks, InkRunningPastAnEndIsOvershoot) {
  const FrontView view = viewAt(4.0);
  const std::vector<Eigen::Vector2d> longer = {{-0.05, 0.0}, {0.054, 0.0}};  // 4 mm past the end
  const StrokeBreakSummary b = strokeBreaks({kLine}, inkOf(longer, view, 1.0), view, 0.5);
  ASSERT_EQ(b.strokes.size(), 1u);
  EXPECT_NEAR(b.strokes[0].end_overshoot_mm, 4.0, 0.5);
  EXPECT_LT(b.strokes[0].start_overshoot_mm, 0.5);
  EXPECT_NEAR(b.max_overshoot_mm, 4.0, 0.5);
}

TEST(StrokeBreaks, AStrokeEndingOnAnotherIsNoOvershoot) {
  const FrontView view = viewAt(4.0);
  // A "T": the stem ends on the bar.
  const std::vector<Eigen::Vector2d> bar = {{-0.03, -0.02}, {0.03, -0.02}};
  const std::vector<Eigen::Vector2d> stem = {{0.0, 0.02}, {0.0, -0.02}};
  cv::Mat ink = inkOf(bar, view, 1.0) | inkOf(stem, view, 1.0);
  const StrokeBreakSummary b = strokeBreaks({bar, stem}, ink, view, 0.5);
  EXPECT_LT(b.strokes[1].end_overshoot_mm, 0.5);
}

TEST(StrokeBreaks, NoInkIsAllMissing) {
  const FrontView view = viewAt(2.0);
  const StrokeBreakSummary b = strokeBreaks({kLine}, cv::Mat::zeros(view.size(), CV_8UC1), view, 0.5);
  EXPECT_EQ(b.breaks, 1);
  EXPECT_NEAR(b.missing_fraction, 1.0, 0.01);
}

TEST(StrokeBreaks, TheTruthViewPutsSheetInkWhereTheFrontViewHasIt) {
  // A sheet-coordinate ink image at 4 px/mm, its origin at the sheet's
  // corner (as the twin's): a dot at sheet point (0.02, -0.03).
  const double ink_ppm = 4000.0;  // px per m
  const double width = 0.42, height = 0.297;
  cv::Mat ink =
      cv::Mat::zeros(static_cast<int>(height * ink_ppm), static_cast<int>(width * ink_ppm), CV_8UC1);
  auto inkPixel = [&](const Eigen::Vector2d& p) {
    return cv::Point2d((p.x() + width / 2) * ink_ppm - 0.5, (p.y() + height / 2) * ink_ppm - 0.5);
  };
  const Eigen::Vector2d point(0.02, -0.03);
  cv::circle(ink, cv::Point(cvRound(inkPixel(point).x), cvRound(inkPixel(point).y)), 8, cv::Scalar(255),
             cv::FILLED);
  for (const double ppm : {4.0, 2.0}) {
    const FrontView view = viewAt(ppm);
    const DrawingImage truth = truthFrontView(ink, inkPixel, view);
    cv::Moments m = cv::moments(truth.ink, true);
    ASSERT_GT(m.m00, 0);
    const cv::Point2d expected = view.pixel(point);
    EXPECT_NEAR(m.m10 / m.m00, expected.x, 0.6);
    EXPECT_NEAR(m.m01 / m.m00, expected.y, 0.6);
  }
}

TEST(StrokeBreaks, ABlankDrawingFailsWithoutAnyBound) {
  Scenario scenario;  // no bounds
  nlohmann::json blank = {
      {"expected_length_mm", 500.0}, {"ink_length_mm", 0.0}, {"truth_ink_length_mm", 20.0}};
  const std::vector<std::string> missed = boundViolations(blank, scenario);
  ASSERT_EQ(missed.size(), 2u);
  EXPECT_NE(missed[0].find("the drawing is blank"), std::string::npos);
  // A scribble far from the expected lines is no blank (its bounds judge it).
  nlohmann::json drawn = {
      {"expected_length_mm", 500.0}, {"ink_length_mm", 400.0}, {"truth_ink_length_mm", 20.0}};
  ASSERT_EQ(boundViolations(drawn, scenario).size(), 1u);
  drawn["truth_ink_length_mm"] = 300.0;
  EXPECT_TRUE(boundViolations(drawn, scenario).empty());
}

}  // namespace
}  // namespace baxter
