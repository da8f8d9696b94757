// The stretches of a drawing's strokes that its ink leaves out
// (missingStretches): what completing a drawing draws again.
#include <gtest/gtest.h>

#include <cmath>

#include "evaluation/missing_stretches.h"

namespace baxter {
namespace {

FrontView view() {
  FrontView v;
  v.px_per_mm = 4.0;
  return v;
}

// The ink of paths drawn 1 mm wide.
cv::Mat inkOf(const SheetPolylines& paths) { return pathImage(paths, view(), 0.001).ink; }

std::vector<Eigen::Vector2d> line(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return {a, b}; }

std::vector<Eigen::Vector2d> circle(double radius, int points = 400) {
  std::vector<Eigen::Vector2d> c;
  for (int i = 0; i <= points; ++i) {
    const double t = 2 * M_PI * i / points;
    c.emplace_back(radius * std::cos(t), radius * std::sin(t));
  }
  return c;
}

TEST(MissingStretches, AGapInALineIsOneStretchReachingIntoTheInkEitherSide) {
  // 100 mm along x, the ink leaving out x from 10 to 20 mm.
  const SheetPolylines strokes = {line({-0.05, 0}, {0.05, 0})};
  const cv::Mat ink = inkOf({line({-0.05, 0}, {0.01, 0}), line({0.02, 0}, {0.05, 0})});
  const std::vector<MissingStretch> stretches = missingStretches(strokes, ink, view());
  ASSERT_EQ(stretches.size(), 1u);
  const MissingStretch& s = stretches[0];
  EXPECT_EQ(s.stroke, 0);
  // The ink's round ends (0.5 mm) cover part of the gap; within 0.5 mm of
  // them counts as inked.
  EXPECT_NEAR(s.missing_mm, 10.0 - 2 * (0.5 + 0.5), 0.6);
  // 1 mm of overlap either side of the missing run.
  EXPECT_NEAR(s.from_mm, 60.0 + 1.0 - 1.0, 0.6);
  EXPECT_NEAR(s.to_mm, 70.0 - 1.0 + 1.0, 0.6);
  ASSERT_GE(s.path.size(), 2u);
  EXPECT_NEAR(s.path.front().x(), 0.01, 0.0006);
  EXPECT_NEAR(s.path.back().x(), 0.02, 0.0006);
  for (const Eigen::Vector2d& p : s.path) EXPECT_NEAR(p.y(), 0.0, 1e-12) << "on the stroke's own line";
}

TEST(MissingStretches, ShortGapsAreLeftAndNearGapsAreJoined) {
  const SheetPolylines strokes = {line({-0.05, 0}, {0.05, 0})};
  // A 2.5 mm gap (0.5 mm missing once the ink's round ends are counted)
  // and, past it, gaps from 0 to 5 and from 5.5 to 12 mm: their missing runs
  // (1-4 and 6.5-11 mm) are 2.5 mm apart.
  const cv::Mat ink = inkOf({line({-0.05, 0}, {-0.03, 0}), line({-0.0275, 0}, {0.0, 0}),
                             line({0.005, 0}, {0.0055, 0}), line({0.012, 0}, {0.05, 0})});
  const std::vector<MissingStretch> stretches = missingStretches(strokes, ink, view());
  ASSERT_EQ(stretches.size(), 1u) << "the short gap is left, the near two are one";
  EXPECT_NEAR(stretches[0].from_mm, 51.0 - 1.0, 0.6);
  EXPECT_NEAR(stretches[0].to_mm, 61.0 + 1.0, 0.6);
  EXPECT_NEAR(stretches[0].missing_mm, 3.0 + 4.5, 0.6);
  MissingStretchConfig apart;
  apart.join_gap_mm = 1.0;
  EXPECT_EQ(missingStretches(strokes, ink, view(), apart).size(), 2u);
}

TEST(MissingStretches, InkBesideTheLineIsNoLine) {
  // The whole line drawn 1.5 mm to the side: within the coverage's
  // tolerance of the line, not on it.
  const SheetPolylines strokes = {line({-0.05, 0}, {0.05, 0})};
  const cv::Mat ink = inkOf({line({-0.05, 0.0015}, {0.05, 0.0015})});
  const std::vector<MissingStretch> stretches = missingStretches(strokes, ink, view());
  ASSERT_EQ(stretches.size(), 1u);
  EXPECT_NEAR(stretches[0].missing_mm, 100.0, 0.3);
  // Drawn 0.3 mm to the side, the line is there.
  EXPECT_TRUE(missingStretches(strokes, inkOf({line({-0.05, 0.0003}, {0.05, 0.0003})}), view()).empty());
}

TEST(MissingStretches, AClosedStrokesGapRoundItsFirstPointIsOneStretch) {
  // A circle of 20 mm radius (its first point at angle 0), the ink leaving
  // out the angles from -0.3 to 0.3 rad (12 mm of arc).
  const SheetPolylines strokes = {circle(0.02)};
  std::vector<Eigen::Vector2d> arc;
  for (int i = 0; i <= 200; ++i) {
    const double t = 0.3 + (2 * M_PI - 0.6) * i / 200;
    arc.emplace_back(0.02 * std::cos(t), 0.02 * std::sin(t));
  }
  const std::vector<MissingStretch> stretches = missingStretches(strokes, inkOf({arc}), view());
  ASSERT_EQ(stretches.size(), 1u);
  const MissingStretch& s = stretches[0];
  EXPECT_NEAR(s.missing_mm, 12.0 - 2 * 1.0, 0.8);
  const double length_mm = 2 * M_PI * 20;
  EXPECT_GT(s.to_mm, length_mm) << "it goes on past the first point";
  EXPECT_NEAR(s.to_mm - s.from_mm, 12.0, 0.8);
  // Its path runs from below the x axis to above it, through (20, 0) mm.
  EXPECT_LT(s.path.front().y(), 0.0);
  EXPECT_GT(s.path.back().y(), 0.0);
  double nearest = 1e9;
  for (const Eigen::Vector2d& p : s.path) nearest = std::min(nearest, (p - Eigen::Vector2d(0.02, 0)).norm());
  EXPECT_LT(nearest, 1e-6);
}

TEST(MissingStretches, NoInkAtAllIsEveryStrokeWhole) {
  const SheetPolylines strokes = {line({-0.05, 0}, {0.05, 0}), circle(0.02)};
  const std::vector<MissingStretch> stretches = missingStretches(strokes, cv::Mat(), view());
  ASSERT_EQ(stretches.size(), 2u);
  EXPECT_NEAR(stretches[0].from_mm, 0.0, 1e-9);
  EXPECT_NEAR(stretches[0].to_mm, 100.0, 1e-6);
  EXPECT_NEAR(stretches[1].to_mm - stretches[1].from_mm, 2 * M_PI * 20, 0.1);
  EXPECT_EQ(stretchPaths(stretches).size(), 2u);
}

TEST(MissingStretches, NothingIsMissingUnderTheDotsBlankSquares) {
  // A line along the top edge of the drawing zone, through the upper dots'
  // blanked squares, drawn whole: only the squares show no ink, and they
  // are not missing.
  const FrontView v = view();
  const double y = -v.zone_height / 2;
  const SheetPolylines strokes = {line({-v.zone_width / 2, y}, {v.zone_width / 2, y})};
  cv::Mat ink = inkOf(strokes);
  const int blank = static_cast<int>(std::lround(v.dot_blank_mm * v.px_per_mm));
  ink(cv::Rect(0, 0, blank, blank)).setTo(0);
  ink(cv::Rect(ink.cols - blank, 0, blank, blank)).setTo(0);
  EXPECT_TRUE(missingStretches(strokes, ink, v).empty());
}

}  // namespace
}  // namespace baxter
