// The expected picture from the input itself: a star outline's reference
// has the star's own length and shows spurs as extra length (a mitred
// star's reference runs into its mitres); shapes' and SVGs' references lie
// on their planned strokes; an image fitted by size is placed where its
// strokes are; spurs and gaps drawn by hand are extra and missing length.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "evaluation/drawing_evaluation.h"
#include "evaluation/input_reference_image.h"
#include "planning/stroke_plan.h"

namespace baxter {
namespace {

SheetPolylines polylines(const std::vector<Stroke>& strokes) {
  SheetPolylines paths;
  for (const Stroke& stroke : strokes) paths.push_back(stroke.points);
  return paths;
}

// A five-pointed star outline, drawn in black on white, and its centre
// line's length (px): ten edges from an outer point to an inner one.
struct StarImage {
  std::string path;
  double length_px = 0.0;
};

StarImage starImage(int side, double outer_radius, int line_width, const std::string& name) {
  const double inner_radius = outer_radius * std::cos(2 * M_PI / 5) / std::cos(M_PI / 5);
  cv::Mat image(side, side, CV_8UC1, cv::Scalar(255));
  constexpr int kShift = 4;
  std::vector<cv::Point> points;
  std::vector<Eigen::Vector2d> exact;
  for (int k = 0; k < 10; ++k) {
    const double a = -M_PI / 2 + k * M_PI / 5, radius = k % 2 == 0 ? outer_radius : inner_radius;
    exact.emplace_back((side - 1) / 2.0 + radius * std::cos(a), (side - 1) / 2.0 + radius * std::sin(a));
    points.emplace_back(cvRound(exact.back().x() * (1 << kShift)), cvRound(exact.back().y() * (1 << kShift)));
  }
  cv::polylines(image, std::vector<std::vector<cv::Point>>{points}, true, cv::Scalar(0), line_width,
                cv::LINE_8, kShift);
  StarImage star;
  star.path = ::testing::TempDir() + "/" + name + ".png";
  cv::imwrite(star.path, image);
  for (int k = 0; k < 10; ++k) star.length_px += (exact[(k + 1) % 10] - exact[k]).norm();
  return star;
}

TEST(InputReference, AStarOutlinesReferenceHasItsLengthAndShowsSpursAsExtraLength) {
  const double mm_per_px = 0.25;
  const StarImage star = starImage(800, 340, 10, "star_outline");
  StrokePlanConfig config;
  config.metres_per_pixel = mm_per_px / 1000;
  const StrokePlan plan = planStrokes(star.path, config);
  ASSERT_TRUE(plan.reference.isImage());
  const FrontView view;
  const DrawingImage reference = referenceImage(plan.reference, view);
  const DrawingImage planned = pathImage(polylines(plan.strokes), view);
  const double known_mm = star.length_px * mm_per_px;
  const double reference_mm = centreLineLengthMm(reference.centre_line, view);
  const double planned_mm = penDownLength(plan.strokes) * 1000;
  const DrawingComparison c = compareDrawings(reference, planned, view);
  std::cout << "star: known " << known_mm << " mm, reference centre line " << reference_mm
            << " mm, planned pen-down " << planned_mm << " mm, planned centre line "
            << centreLineLengthMm(planned.centre_line, view) << " mm; missing " << c.missing_length_mm
            << " mm, extra " << c.extra_length_mm << " mm, coverage " << c.coverage << ", chamfer "
            << c.chamfer_mm << " mm\n";
  // Thinning pulls the five acute tips back a little (the planner's own
  // strokes more): the reference is 2.8 % short.
  EXPECT_NEAR(reference_mm, known_mm, 0.04 * known_mm);
  // This star's planned strokes keep no spur; they follow the reference.
  EXPECT_LT(c.extra_length_mm, 1.0);
  EXPECT_LT(c.missing_length_mm, 0.02 * known_mm);

  // Spurs of 9 mm added by hand at the five points, outwards along each
  // point's bisector, show as extra length: each but the part still within
  // the tolerance (1.5 mm) of the reference's tip, which thinning pulls back
  // from the true point (so that less than the tolerance is near).
  const double spur_mm = 9.0, outer_radius_mm = 340 * mm_per_px;
  SheetPolylines spurred = polylines(plan.strokes);
  for (int k = 0; k < 5; ++k) {
    const double a = -M_PI / 2 + k * 2 * M_PI / 5;
    const Eigen::Vector2d out(std::cos(a), std::sin(a));
    spurred.push_back({outer_radius_mm / 1000 * out, (outer_radius_mm + spur_mm) / 1000 * out});
  }
  const DrawingComparison with_spurs = compareDrawings(reference, pathImage(spurred, view), view);
  const double beyond_mm = 5 * (spur_mm - 1.5);
  std::cout << "star with spurs: extra " << with_spurs.extra_length_mm << " mm for " << beyond_mm
            << " mm of spur beyond the tolerance (" << 5 * spur_mm << " mm in all), coverage "
            << with_spurs.coverage << "\n";
  EXPECT_GT(with_spurs.extra_length_mm - c.extra_length_mm, 0.97 * beyond_mm);
  EXPECT_LT(with_spurs.extra_length_mm - c.extra_length_mm, 1.02 * 5 * spur_mm);
  // What coverage cannot see: every expected pixel is still covered.
  EXPECT_GT(with_spurs.coverage, 0.98);
}

// The polygon with every edge moved by distance outwards (negative:
// inwards), its corners mitred.
std::vector<Eigen::Vector2d> offsetPolygon(const std::vector<Eigen::Vector2d>& corners, double distance) {
  const size_t n = corners.size();
  std::vector<Eigen::Vector2d> moved;
  for (size_t j = 0; j < n; ++j) {
    const Eigen::Vector2d a = corners[(j + n - 1) % n], b = corners[j], c = corners[(j + 1) % n];
    const Eigen::Vector2d t0 = (b - a).normalized(), t1 = (c - b).normalized();
    const Eigen::Vector2d p0 = a + distance * Eigen::Vector2d(t0.y(), -t0.x());
    const Eigen::Vector2d p1 = b + distance * Eigen::Vector2d(t1.y(), -t1.x());
    Eigen::Matrix2d m;
    m << t0, -t1;
    moved.push_back(p0 + (m.inverse() * (p1 - p0)).x() * t0);
  }
  return moved;
}

// The reference of an image is its ink's own centre line: a star outline
// drawn with mitred corners has the mitres' points in it (thinning runs
// into each), about 7 mm beyond each of the five points for a 7.5 mm line, and
// strokes that draw them are not extra.
TEST(InputReference, AMitredStarsReferenceRunsIntoItsMitres) {
  const int side = 800;
  const double outer_radius = 340, inner_radius = outer_radius * std::cos(2 * M_PI / 5) / std::cos(M_PI / 5);
  const double line_width = 30, mm_per_px = 0.25;
  std::vector<Eigen::Vector2d> corners;
  double known_px = 0;
  for (int k = 0; k < 10; ++k) {
    const double a = -M_PI / 2 + k * M_PI / 5, radius = k % 2 == 0 ? outer_radius : inner_radius;
    corners.emplace_back((side - 1) / 2.0 + radius * std::cos(a), (side - 1) / 2.0 + radius * std::sin(a));
  }
  for (int k = 0; k < 10; ++k) known_px += (corners[(k + 1) % 10] - corners[k]).norm();
  cv::Mat image(side, side, CV_8UC1, cv::Scalar(255));
  for (const double sign : {1.0, -1.0}) {
    std::vector<cv::Point> points;
    for (const Eigen::Vector2d& p : offsetPolygon(corners, sign * line_width / 2))
      points.emplace_back(cvRound(p.x() * 16), cvRound(p.y() * 16));
    cv::fillPoly(image, std::vector<std::vector<cv::Point>>{points}, cv::Scalar(sign > 0 ? 0 : 255),
                 cv::LINE_8, 4);
  }
  const std::string path = ::testing::TempDir() + "/star_mitred.png";
  cv::imwrite(path, image);
  StrokePlanConfig config;
  config.metres_per_pixel = mm_per_px / 1000;
  const StrokePlan plan = planStrokes(path, config);
  const FrontView view;
  const DrawingImage reference = referenceImage(plan.reference, view);
  const DrawingComparison c = compareDrawings(reference, pathImage(polylines(plan.strokes), view), view);
  const double known_mm = known_px * mm_per_px,
               reference_mm = centreLineLengthMm(reference.centre_line, view);
  std::cout << "mitred star: known " << known_mm << " mm, reference centre line " << reference_mm
            << " mm, planned pen-down " << penDownLength(plan.strokes) * 1000 << " mm; missing "
            << c.missing_length_mm << " mm, extra " << c.extra_length_mm << " mm\n";
  EXPECT_GT(reference_mm - known_mm, 5 * 4.0);
  EXPECT_LT(c.extra_length_mm, 1.0);
  EXPECT_LT(c.missing_length_mm, 1.0);
}

TEST(InputReference, ACircleShapesReferenceIsTheTrueCircleOnItsStrokes) {
  const StrokePlan plan = planStrokes("shape:circle:100", StrokePlanConfig());
  ASSERT_FALSE(plan.reference.isImage());
  ASSERT_EQ(plan.reference.paths.size(), 1u);
  double largest_step = 0, largest_radius_error = 0;
  const std::vector<Eigen::Vector2d>& points = plan.reference.paths[0].points;
  for (size_t i = 0; i < points.size(); ++i) {
    largest_radius_error = std::max(largest_radius_error, std::abs(points[i].norm() - 0.05));
    if (i > 0) largest_step = std::max(largest_step, (points[i] - points[i - 1]).norm());
  }
  EXPECT_LE(largest_step, kReferenceSampleSpacing);
  EXPECT_LT(largest_radius_error, 1e-12);
  const FrontView view;
  const DrawingImage reference = referenceImage(plan.reference, view);
  const DrawingImage planned = pathImage(polylines(plan.strokes), view);
  const DrawingComparison c = compareDrawings(reference, planned, view);
  const double length_mm = centreLineLengthMm(reference.centre_line, view);
  std::cout << "circle: reference centre line " << length_mm << " mm (pi 100 = " << M_PI * 100
            << "), missing " << c.missing_length_mm << " mm, extra " << c.extra_length_mm << " mm\n";
  EXPECT_NEAR(length_mm, M_PI * 100, 0.02 * M_PI * 100);
  EXPECT_LT(c.missing_length_mm, 0.5);
  EXPECT_LT(c.extra_length_mm, 0.5);
}

TEST(InputReference, AnSvgsReferenceIsItsFlattenedPathsOnItsStrokes) {
  StrokePlanConfig config;
  config.fit_size = {0.25, 0.2};
  const StrokePlan plan =
      planStrokes(std::string(BAXTER_SOURCE_DIR) + "/tests/fixtures/svg/shapes.svg", config);
  ASSERT_FALSE(plan.reference.isImage());
  EXPECT_EQ(plan.reference.paths.size(), plan.strokes.size());
  EXPECT_NEAR(penDownLength(plan.reference.paths), penDownLength(plan.strokes), 1e-9);
  const FrontView view;
  const DrawingImage reference = referenceImage(plan.reference, view);
  const DrawingImage planned = pathImage(polylines(plan.strokes), view);
  const DrawingComparison c = compareDrawings(reference, planned, view);
  std::cout << "svg: reference centre line " << centreLineLengthMm(reference.centre_line, view)
            << " mm, pen-down " << penDownLength(plan.strokes) * 1000 << " mm, missing "
            << c.missing_length_mm << " mm, extra " << c.extra_length_mm << " mm\n";
  EXPECT_LT(c.missing_length_mm, 0.5);
  EXPECT_LT(c.extra_length_mm, 0.5);
}

// The centroid of a centre line, mm in the front view.
Eigen::Vector2d centroidMm(const cv::Mat& line, const FrontView& view) {
  const cv::Moments m = cv::moments(line, true);
  return Eigen::Vector2d(m.m10 / m.m00, m.m01 / m.m00) / view.px_per_mm;
}

TEST(InputReference, AnImageFittedBySizeIsPlacedWhereItsStrokesAre) {
  const FrontView view;
  for (const std::string& path : {std::string(BAXTER_SOURCE_DIR) + "/tests/fixtures/images/house.png",
                                  starImage(600, 200, 7, "star_fitted").path}) {
    StrokePlanConfig config;
    config.fit_size = {0.18, 0.12};
    config.centre = {0.03, -0.02};
    const StrokePlan plan = planStrokes(path, config);
    ASSERT_TRUE(plan.reference.isImage());
    EXPECT_EQ(plan.reference.ink.size(), plan.raster.processed_size);
    const DrawingImage reference = referenceImage(plan.reference, view);
    const DrawingImage planned = pathImage(polylines(plan.strokes), view);
    const DrawingComparison c = compareDrawings(reference, planned, view);
    const Eigen::Vector2d shift_mm =
        centroidMm(reference.centre_line, view) - centroidMm(planned.centre_line, view);
    std::cout << path << ": chamfer reference to planned " << c.chamfer_mm << " mm, p95 " << c.p95_distance_mm
              << " mm, centroid shift " << shift_mm.transpose() << " mm, missing " << c.missing_length_mm
              << " mm, extra " << c.extra_length_mm << " mm\n";
    EXPECT_LT(c.chamfer_mm, 0.5) << path;
    EXPECT_LT(shift_mm.norm(), 0.4) << path;

    // Reduced before thinning, the image's reference (its map undoes the
    // reduction too) lies on the one at full size, within half a reduced
    // pixel. At a given scale: a fit would follow the reduced image's
    // strokes, and what the planner makes of so coarse an image is another
    // matter.
    config.fit_size = Eigen::Vector2d::Zero();
    config.metres_per_pixel = 0.3e-3;
    const DrawingImage full = referenceImage(planStrokes(path, config).reference, view);
    config.extraction.max_image_pixels = 150L * 100L;
    const StrokePlan reduced_plan = planStrokes(path, config);
    ASSERT_TRUE(reduced_plan.raster.downscaled());
    const DrawingImage reduced = referenceImage(reduced_plan.reference, view);
    const DrawingComparison r = compareDrawings(full, reduced, view);
    const double reduced_px_mm = reduced_plan.reference.sheet_from_pixel(0, 0) * 1000;
    const Eigen::Vector2d reduced_shift_mm =
        centroidMm(reduced.centre_line, view) - centroidMm(full.centre_line, view);
    std::cout << "  reduced to " << reduced_plan.raster.processed_size << " px (" << reduced_px_mm
              << " mm each): chamfer to the full-size reference " << r.chamfer_mm << " mm, centroid shift "
              << reduced_shift_mm.transpose() << " mm\n";
    EXPECT_LT(r.chamfer_mm, 0.5 * reduced_px_mm) << path;
    EXPECT_LT(reduced_shift_mm.norm(), 0.5 * reduced_px_mm) << path;
  }
}

// Spurs of known length added to a drawn circle are extra length, a part
// left out is missing length, each less the tolerance where it leaves the
// reference.
TEST(InputReference, SpursAddedByHandAreExtraLengthAndAGapIsMissingLength) {
  const FrontView view;
  const StrokePlan plan = planStrokes("shape:circle:120", StrokePlanConfig());
  const DrawingImage reference = referenceImage(plan.reference, view);
  SheetPolylines drawn = polylines(plan.reference.paths);
  const double spur = 0.010, radius = 0.060, tolerance_mm = 1.5;
  for (int k = 0; k < 5; ++k) {
    const Eigen::Vector2d out(std::cos(k * 2 * M_PI / 5 + 0.3), std::sin(k * 2 * M_PI / 5 + 0.3));
    drawn.push_back({radius * out, (radius + spur) * out});
  }
  const DrawingComparison with_spurs = compareDrawings(reference, pathImage(drawn, view), view, tolerance_mm);
  const double spurs_beyond_mm = 5 * (spur * 1000 - tolerance_mm);
  std::cout << "spurs: extra " << with_spurs.extra_length_mm << " mm of " << spurs_beyond_mm
            << " mm beyond the tolerance, missing " << with_spurs.missing_length_mm << " mm\n";
  EXPECT_NEAR(with_spurs.extra_length_mm, spurs_beyond_mm, 0.06 * spurs_beyond_mm);
  EXPECT_LT(with_spurs.missing_length_mm, 0.5);

  // A quarter of the circle left out.
  SheetPolylines three_quarters(1);
  for (const Eigen::Vector2d& p : plan.reference.paths[0].points) {
    if (!(p.x() > 0 && p.y() > 0)) {
      three_quarters.back().push_back(p);
    } else if (!three_quarters.back().empty()) {
      three_quarters.emplace_back();
    }
  }
  const DrawingComparison gap =
      compareDrawings(reference, pathImage(three_quarters, view), view, tolerance_mm);
  const double gap_mm = M_PI / 2 * radius * 1000 - 2 * tolerance_mm;
  std::cout << "gap: missing " << gap.missing_length_mm << " mm of " << gap_mm << " mm, extra "
            << gap.extra_length_mm << " mm\n";
  EXPECT_NEAR(gap.missing_length_mm, gap_mm, 0.04 * gap_mm);
  EXPECT_LT(gap.extra_length_mm, 0.5);

  // Nothing drawn: all of the reference is missing.
  const DrawingImage nothing = pathImage({}, view);
  const DrawingComparison empty = compareDrawings(reference, nothing, view, tolerance_mm);
  EXPECT_NEAR(empty.missing_length_mm, centreLineLengthMm(reference.centre_line, view), 1e-6);
  EXPECT_EQ(empty.extra_length_mm, 0.0);
}

}  // namespace
}  // namespace baxter
