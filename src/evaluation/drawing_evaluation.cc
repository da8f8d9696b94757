#include "evaluation/drawing_evaluation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>

namespace baxter {

cv::Size FrontView::size() const {
  return {static_cast<int>(std::lround(zone_width * 1000 * px_per_mm)) + 1,
          static_cast<int>(std::lround(zone_height * 1000 * px_per_mm)) + 1};
}

FrontView frontViewOf(const SheetConfig& sheet) {
  FrontView view;
  view.zone_width = sheet.dot_spacing_x;
  view.zone_height = sheet.dot_spacing_y;
  return view;
}

cv::Point2d FrontView::pixel(const Eigen::Vector2d& p) const {
  return {(p.x() + zone_width / 2) * 1000 * px_per_mm, (p.y() + zone_height / 2) * 1000 * px_per_mm};
}

bool FrontView::blanked(const Eigen::Vector2d& p) const {
  const double half = dot_blank_mm / 1000.0;
  if (std::abs(std::abs(p.x()) - zone_width / 2) <= half &&
      std::abs(std::abs(p.y()) - zone_height / 2) <= half)
    return true;
  const double mark = mark_blank_mm / 1000.0;
  return std::any_of(blanked_marks.begin(), blanked_marks.end(), [&](const Eigen::Vector2d& m) {
    return std::abs(p.x() - m.x()) <= mark && std::abs(p.y() - m.y()) <= mark;
  });
}

cv::Mat warpToFrontView(const cv::Mat& camera_image, const std::array<Eigen::Vector2d, 4>& dot_pixels,
                        const FrontView& view) {
  const cv::Size size = view.size();
  const cv::Point2f from[4] = {
      {static_cast<float>(dot_pixels[0].x()), static_cast<float>(dot_pixels[0].y())},
      {static_cast<float>(dot_pixels[1].x()), static_cast<float>(dot_pixels[1].y())},
      {static_cast<float>(dot_pixels[2].x()), static_cast<float>(dot_pixels[2].y())},
      {static_cast<float>(dot_pixels[3].x()), static_cast<float>(dot_pixels[3].y())}};
  const float w = static_cast<float>(size.width - 1), h = static_cast<float>(size.height - 1);
  const cv::Point2f to[4] = {{0, 0}, {w, 0}, {w, h}, {0, h}};
  cv::Mat grey;
  if (camera_image.channels() == 3) {
    cv::cvtColor(camera_image, grey, cv::COLOR_BGR2GRAY);
  } else {
    grey = camera_image;
  }
  cv::Mat front;
  cv::warpPerspective(grey, front, cv::getPerspectiveTransform(from, to), size, cv::INTER_LINEAR,
                      cv::BORDER_CONSTANT, cv::Scalar(255));
  return front;
}

Eigen::Vector2d drawingShift(const DrawingImage& expected, const DrawingImage& drawn, const FrontView& view) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (expected.ink.empty() || drawn.ink.empty() || expected.ink.size() != drawn.ink.size() ||
      cv::countNonZero(expected.ink) == 0 || cv::countNonZero(drawn.ink) == 0)
    return Eigen::Vector2d(nan, nan);
  cv::Mat a, b;
  expected.ink.convertTo(a, CV_64F, 1.0 / 255);
  drawn.ink.convertTo(b, CV_64F, 1.0 / 255);
  // Lines of different widths correlate best smoothed a little (a pen's
  // line against the expected one drawn 2 mm wide).
  const double sigma = std::max(1.0, view.px_per_mm);
  cv::GaussianBlur(a, a, cv::Size(), sigma);
  cv::GaussianBlur(b, b, cv::Size(), sigma);
  const cv::Point2d shift = cv::phaseCorrelate(a, b);
  return Eigen::Vector2d(shift.x, shift.y) / (view.px_per_mm * 1000.0);
}

DrawingImage drawnImage(const cv::Mat& front_view_grey, const FrontView& view, int threshold) {
  DrawingImage image;
  cv::threshold(front_view_grey, image.ink, threshold, 255, cv::THRESH_BINARY_INV);
  const int blank = static_cast<int>(std::lround(view.dot_blank_mm * view.px_per_mm));
  const cv::Size size = view.size();
  for (const cv::Point corner : {cv::Point(0, 0), cv::Point(size.width - 1, 0),
                                 cv::Point(size.width - 1, size.height - 1), cv::Point(0, size.height - 1)}) {
    cv::rectangle(image.ink, corner - cv::Point(blank, blank), corner + cv::Point(blank, blank),
                  cv::Scalar(0), cv::FILLED);
  }
  const double mark = view.mark_blank_mm * view.px_per_mm;
  for (const Eigen::Vector2d& m : view.blanked_marks) {
    const cv::Point2d c = view.pixel(m);
    cv::rectangle(image.ink, cv::Point(cvFloor(c.x - mark), cvFloor(c.y - mark)),
                  cv::Point(cvCeil(c.x + mark), cvCeil(c.y + mark)), cv::Scalar(0), cv::FILLED);
  }
  image.centre_line = centreLineOf(image.ink);
  image.length_line = image.centre_line;
  return image;
}

cv::Mat centreLineOf(const cv::Mat& ink) {
  // Thinning passes over the whole image until nothing changes, and a
  // pixel changes only by its 3 x 3 neighbourhood: the ink's bounding box
  // with a pixel of blank around it gives the same line, in a fraction of
  // the time for a drawing that fills part of the sheet.
  cv::Mat centre_line = cv::Mat::zeros(ink.size(), CV_8UC1);
  std::vector<cv::Point> inked;
  cv::findNonZero(ink, inked);
  if (inked.empty()) return centre_line;
  cv::Rect box = cv::boundingRect(inked);
  box = cv::Rect(box.x - 1, box.y - 1, box.width + 2, box.height + 2) & cv::Rect(cv::Point(0, 0), ink.size());
  cv::Mat thinned;
  cv::ximgproc::thinning(ink(box), thinned, cv::ximgproc::THINNING_GUOHALL);
  thinned.copyTo(centre_line(box));
  return centre_line;
}

DrawingImage pathImage(const SheetPolylines& paths, const FrontView& view, double stroke_width_m) {
  DrawingImage image;
  image.ink = cv::Mat::zeros(view.size(), CV_8UC1);
  image.centre_line = cv::Mat::zeros(view.size(), CV_8UC1);
  constexpr int kShift = 3;
  const double scale = 1 << kShift;
  const int radius =
      std::max(1, static_cast<int>(std::lround(stroke_width_m * 1000 * view.px_per_mm / 2 * scale)));
  const int thickness = std::max(1, static_cast<int>(std::lround(stroke_width_m * 1000 * view.px_per_mm)));
  for (const std::vector<Eigen::Vector2d>& path : paths) {
    cv::Point previous;
    for (size_t i = 0; i < path.size(); ++i) {
      const cv::Point2d p = view.pixel(path[i]);
      const cv::Point fixed(cvRound(p.x * scale), cvRound(p.y * scale));
      cv::circle(image.ink, fixed, radius, cv::Scalar(255), cv::FILLED, cv::LINE_8, kShift);
      if (i > 0) {
        cv::line(image.ink, previous, fixed, cv::Scalar(255), thickness, cv::LINE_8, kShift);
        cv::line(image.centre_line, previous, fixed, cv::Scalar(255), 1, cv::LINE_8, kShift);
      } else {
        cv::line(image.centre_line, fixed, fixed, cv::Scalar(255), 1, cv::LINE_8, kShift);
      }
      previous = fixed;
    }
  }
  return image;
}

namespace {

// Distances (mm) from every centre-line pixel of one image to the nearest
// centre-line pixel of the other, through the other's distance transform.
std::vector<float> distancesTo(const cv::Mat& from_line, const cv::Mat& to_line, double px_per_mm) {
  std::vector<float> distances;
  if (cv::countNonZero(to_line) == 0) return distances;
  cv::Mat background = to_line == 0;
  cv::Mat transform;
  cv::distanceTransform(background, transform, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  for (int r = 0; r < from_line.rows; ++r) {
    const unsigned char* line = from_line.ptr<unsigned char>(r);
    const float* d = transform.ptr<float>(r);
    for (int c = 0; c < from_line.cols; ++c) {
      if (line[c]) distances.push_back(static_cast<float>(d[c] / px_per_mm));
    }
  }
  return distances;
}

// Vossepoel and Smeulders (1982): the length of a digital straight line
// from its chain of steps, errors under 1 % in every direction where the
// plain count (1 and sqrt(2)) is up to 8 % long: a step along a row or a
// column counts 0.980 px, a diagonal one 1.406 px, and every change of
// direction takes off 0.091 px.
constexpr double kEvenStepPx = 0.980, kOddStepPx = 1.406, kCornerPx = 0.091;

// The length each centre-line pixel stands for (px, in the order
// distancesTo visits them): half of each step to its neighbours, less the
// corner term where the two steps through it differ. The steps are taken
// on the line thinned once more (centreLineOf), which takes out the extra
// pixels of a staircase (a path drawn with cv::line from short segments
// has them) that would count two row-and-column steps for one diagonal;
// a pixel taken out stands for no length.
std::vector<float> pixelLengths(const cv::Mat& line, const cv::Mat& thinned = cv::Mat()) {
  const cv::Mat minimal = !thinned.empty() ? thinned : cv::countNonZero(line) > 0 ? centreLineOf(line) : line;
  auto on = [&](int r, int c) {
    return r >= 0 && c >= 0 && r < minimal.rows && c < minimal.cols && minimal.at<uchar>(r, c);
  };
  std::vector<float> lengths;
  for (int r = 0; r < line.rows; ++r) {
    for (int c = 0; c < line.cols; ++c) {
      if (!line.at<uchar>(r, c)) continue;
      if (!on(r, c)) {
        lengths.push_back(0.0f);
        continue;
      }
      double steps = 0.0;
      std::vector<cv::Point> neighbours;
      for (const cv::Point d : {cv::Point(1, 0), cv::Point(-1, 0), cv::Point(0, 1), cv::Point(0, -1)}) {
        if (on(r + d.y, c + d.x)) {
          steps += kEvenStepPx;
          neighbours.push_back(d);
        }
      }
      // A diagonal joined already through a pixel beside both ends is not
      // a step of its own.
      for (const cv::Point d : {cv::Point(1, 1), cv::Point(-1, 1), cv::Point(1, -1), cv::Point(-1, -1)}) {
        if (on(r + d.y, c + d.x) && !on(r + d.y, c) && !on(r, c + d.x)) {
          steps += kOddStepPx;
          neighbours.push_back(d);
        }
      }
      double length = 0.5 * steps;
      if (neighbours.size() == 2 && neighbours[0] + neighbours[1] != cv::Point(0, 0)) length -= kCornerPx;
      lengths.push_back(static_cast<float>(length));
    }
  }
  return lengths;
}

// The length (mm) of the pixels whose distance is beyond the limit; all of
// them when there are no distances (nothing to be near).
double lengthBeyond(const std::vector<float>& lengths_px, const std::vector<float>& distances, double limit,
                    double px_per_mm) {
  double sum = 0.0;
  for (size_t i = 0; i < lengths_px.size(); ++i) {
    if (distances.empty() || distances[i] > limit) sum += lengths_px[i];
  }
  return sum / px_per_mm;
}

double mean(const std::vector<float>& values) {
  double sum = 0;
  for (float v : values) sum += v;
  return values.empty() ? std::numeric_limits<double>::infinity() : sum / values.size();
}

double fractionWithin(const std::vector<float>& values, double limit) {
  if (values.empty()) return 0.0;
  return static_cast<double>(
             std::count_if(values.begin(), values.end(), [&](float v) { return v <= limit; })) /
         values.size();
}

}  // namespace

double centreLineLengthMm(const cv::Mat& centre_line, const FrontView& view) {
  double sum = 0.0;
  for (float length : pixelLengths(centre_line)) sum += length;
  return sum / view.px_per_mm;
}

double centreLineLengthMm(const DrawingImage& image, const FrontView& view) {
  double sum = 0.0;
  for (float length : pixelLengths(image.centre_line, image.length_line)) sum += length;
  return sum / view.px_per_mm;
}

DrawingComparison compareDrawings(const DrawingImage& expected, const DrawingImage& drawn,
                                  const FrontView& view, double tolerance_mm) {
  DrawingComparison result;
  const bool expected_empty = cv::countNonZero(expected.ink) == 0;
  const bool drawn_empty = cv::countNonZero(drawn.ink) == 0;
  result.match = expected_empty || drawn_empty
                     ? std::numeric_limits<double>::infinity()
                     : cv::matchShapes(expected.ink, drawn.ink, cv::CONTOURS_MATCH_I1, 0);
  const std::vector<float> drawn_to_expected =
      distancesTo(drawn.centre_line, expected.centre_line, view.px_per_mm);
  const std::vector<float> expected_to_drawn =
      distancesTo(expected.centre_line, drawn.centre_line, view.px_per_mm);
  result.missing_length_mm = lengthBeyond(pixelLengths(expected.centre_line, expected.length_line),
                                          expected_to_drawn, tolerance_mm, view.px_per_mm);
  result.extra_length_mm = lengthBeyond(pixelLengths(drawn.centre_line, drawn.length_line), drawn_to_expected,
                                        tolerance_mm, view.px_per_mm);
  if (expected_to_drawn.empty() || drawn_to_expected.empty()) {
    // Nothing drawn, or nothing expected: no distances to speak of; all the
    // ink there is, is spurious.
    result.chamfer_mm = result.p95_distance_mm = std::numeric_limits<double>::infinity();
    result.coverage = 0.0;
    result.spurious_ink = drawn_empty ? 0.0 : 1.0;
    return result;
  }
  result.chamfer_mm = 0.5 * (mean(drawn_to_expected) + mean(expected_to_drawn));
  std::vector<float> all = drawn_to_expected;
  all.insert(all.end(), expected_to_drawn.begin(), expected_to_drawn.end());
  const size_t p95 = std::min(all.size() - 1, static_cast<size_t>(std::ceil(0.95 * all.size())) - 1);
  std::nth_element(all.begin(), all.begin() + p95, all.end());
  result.p95_distance_mm = all[p95];
  result.coverage = fractionWithin(expected_to_drawn, tolerance_mm);
  result.spurious_ink = 1.0 - fractionWithin(drawn_to_expected, tolerance_mm);
  return result;
}

}  // namespace baxter
