#include "evaluation/stroke_breaks.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace baxter {

namespace {

// A stroke resampled at an even step along its length, in front-view pixels.
struct Resampled {
  std::vector<cv::Point2d> points;
  double step_px = 1.0;
  bool closed = false;
};

Resampled resample(const std::vector<Eigen::Vector2d>& path, const FrontView& view, double step_px) {
  Resampled out;
  out.step_px = step_px;
  if (path.empty()) return out;
  std::vector<cv::Point2d> px;
  px.reserve(path.size());
  for (const Eigen::Vector2d& p : path) px.push_back(view.pixel(p));
  out.points.push_back(px.front());
  double carried = 0.0;  // length since the last sample
  for (size_t i = 1; i < px.size(); ++i) {
    const cv::Point2d a = px[i - 1], b = px[i];
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    double along = step_px - carried;
    while (along <= length) {
      out.points.push_back(a + (b - a) * (along / length));
      along += step_px;
    }
    carried = length - (along - step_px);
  }
  if (carried > step_px / 2) out.points.push_back(px.back());
  const cv::Point2d gap = px.back() - px.front();
  // Closed when the ends meet within a pen's width (1 mm).
  out.closed = out.points.size() > 4 && std::hypot(gap.x, gap.y) <= view.px_per_mm;
  return out;
}

// The pixel that holds p (each pixel the square of side 1 about its centre).
bool inkAt(const cv::Mat& ink, const cv::Point2d& p) {
  const int x = static_cast<int>(std::floor(p.x + 0.5)), y = static_cast<int>(std::floor(p.y + 0.5));
  return x >= 0 && y >= 0 && x < ink.cols && y < ink.rows && ink.at<unsigned char>(y, x) != 0;
}

// Whether any ink is on the segment across direction at p, of half_width px.
bool inkAcross(const cv::Mat& ink, const cv::Point2d& p, const cv::Point2d& across, double half_width) {
  for (double s = -half_width; s <= half_width + 1e-9; s += 0.5) {
    if (inkAt(ink, p + across * s)) return true;
  }
  return false;
}

cv::Point2d unit(const cv::Point2d& v) {
  const double n = std::hypot(v.x, v.y);
  return n > 0 ? v / n : cv::Point2d(1, 0);
}

// The sample k steps from i, wrapping round a closed stroke, clamped at the
// ends of an open one.
const cv::Point2d& sampleAt(const Resampled& r, long i) {
  const long n = static_cast<long>(r.points.size());
  if (r.closed) return r.points[static_cast<size_t>(((i % n) + n) % n)];
  return r.points[static_cast<size_t>(std::clamp(i, 0L, n - 1))];
}

// The ink run along the line past an end, from end in direction, until the
// probe finds none or enters another stroke's region (labels), in px.
double inkPastEnd(const cv::Mat& ink, const cv::Mat& labels, int own_label, const cv::Point2d& end,
                  const cv::Point2d& direction, double half_width_px, double search_px) {
  const cv::Point2d across(-direction.y, direction.x);
  double reached = 0.0;
  for (double d = 0.5; d <= search_px; d += 0.5) {
    const cv::Point2d p = end + direction * d;
    const int x = cvRound(p.x), y = cvRound(p.y);
    if (x >= 0 && y >= 0 && x < labels.cols && y < labels.rows) {
      const int label = labels.at<int>(y, x);
      if (label != 0 && label != own_label) break;  // another stroke's ink is not this one's overshoot
    }
    if (!inkAcross(ink, p, across, half_width_px)) break;
    reached = d;
  }
  return reached;
}

}  // namespace

DrawingImage truthFrontView(const cv::Mat& ink_image,
                            const std::function<cv::Point2d(const Eigen::Vector2d&)>& ink_pixel,
                            const FrontView& view) {
  // The affine map front view -> ink image, from three sheet points.
  const Eigen::Vector2d points[3] = {{0, 0}, {0.1, 0}, {0, 0.1}};
  cv::Point2f front[3], ink[3];
  for (int i = 0; i < 3; ++i) {
    const cv::Point2d f = view.pixel(points[i]), k = ink_pixel(points[i]);
    front[i] = cv::Point2f(static_cast<float>(f.x), static_cast<float>(f.y));
    ink[i] = cv::Point2f(static_cast<float>(k.x), static_cast<float>(k.y));
  }
  cv::Mat grey;
  // Ink is dark in a front view: 0 where the truth has ink, as a camera sees it.
  cv::Mat paper;
  cv::bitwise_not(ink_image, paper);
  cv::warpAffine(paper, grey, cv::getAffineTransform(front, ink), view.size(),
                 cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_CONSTANT, cv::Scalar(255));
  return drawnImage(grey, view, 128);
}

StrokeBreakSummary strokeBreaks(const SheetPolylines& strokes, const cv::Mat& ink, const FrontView& view,
                                double half_pen_width_mm, const StrokeBreakConfig& config) {
  StrokeBreakSummary summary;
  summary.missing = cv::Mat::zeros(view.size(), CV_8UC1);
  if (ink.empty()) return summary;
  const double ppm = view.px_per_mm;
  // A quarter of a pixel along the line: every pixel the line crosses
  // square on gets the same number of samples, so that a break of one
  // pixel is as long whatever its phase.
  const double step_px = 0.25;
  const double step_mm = step_px / ppm;
  const double probe_px = config.probe_half_width_mm * ppm;

  // The distance to the nearest ink, for the corners.
  cv::Mat no_ink, distance;
  cv::compare(ink, 0, no_ink, cv::CMP_EQ);
  cv::distanceTransform(no_ink, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  const bool any_ink = cv::countNonZero(ink) > 0;
  // Each stroke's own region (its line widened by the probes), for telling
  // an overshoot from the ink of a stroke that meets it.
  cv::Mat labels = cv::Mat::zeros(view.size(), CV_32SC1);
  const int region =
      std::max(1, cvRound((2 * half_pen_width_mm + 2 * config.overshoot_probe_half_width_mm) * ppm));
  for (size_t k = 0; k < strokes.size(); ++k) {
    std::vector<cv::Point> line;
    for (const Eigen::Vector2d& p : strokes[k]) {
      const cv::Point2d q = view.pixel(p);
      line.emplace_back(cvRound(q.x), cvRound(q.y));
    }
    cv::polylines(labels, line, false, cv::Scalar(static_cast<int>(k) + 1), region);
  }

  double landing_sum = 0.0, corner_sum = 0.0, overshoot_sum = 0.0;
  int overshoot_count = 0;
  for (size_t k = 0; k < strokes.size(); ++k) {
    const Resampled r = resample(strokes[k], view, step_px);
    const long n = static_cast<long>(r.points.size());
    if (n < 2) continue;
    StrokeBreakFigures f;
    f.stroke = static_cast<int>(k);
    f.length_mm = (n - 1) * step_mm;
    const long tangent_span = std::max(1L, std::lround(0.5 * ppm / step_px));  // 0.5 mm either side

    // Ink across the line at each sample.
    std::vector<char> covered(static_cast<size_t>(n));
    for (long i = 0; i < n; ++i) {
      const cv::Point2d t = unit(sampleAt(r, i + tangent_span) - sampleAt(r, i - tangent_span));
      covered[static_cast<size_t>(i)] =
          inkAcross(ink, r.points[static_cast<size_t>(i)], {-t.y, t.x}, probe_px);
    }
    // Runs without ink.
    for (long i = 0; i < n;) {
      if (covered[static_cast<size_t>(i)]) {
        ++i;
        continue;
      }
      long j = i;
      while (j < n && !covered[static_cast<size_t>(j)]) ++j;
      const double run_mm = (j - i) * step_mm;
      if (run_mm >= config.min_break_mm) {
        ++f.breaks;
        f.missing_mm += run_mm;
        f.longest_break_mm = std::max(f.longest_break_mm, run_mm);
        const long landing_end = std::min(j, std::lround(config.landing_length_mm / step_mm));
        if (landing_end > i) f.landing_missing_mm += (landing_end - i) * step_mm;
        std::vector<cv::Point> run;
        for (long m = i; m < j; ++m) {
          const cv::Point2d& p = r.points[static_cast<size_t>(m)];
          run.emplace_back(cvRound(p.x), cvRound(p.y));
        }
        cv::polylines(summary.missing, run, false, cv::Scalar(255), std::max(1, cvRound(0.75 * ppm)));
      }
      i = j;
    }

    // Corners: the sharpest sample of each run of samples turning at least
    // corner_angle_deg between the directions corner_window_mm either side.
    const long window = std::max(1L, std::lround(config.corner_window_mm / step_mm));
    const double min_turn = config.corner_angle_deg * M_PI / 180;
    const long first = r.closed ? 0 : window, last = r.closed ? n : n - window;
    long best = -1;
    double best_turn = 0.0;
    auto closeCorner = [&] {
      if (best < 0) return;
      if (!any_ink) {  // no ink: nothing to measure a corner against (the breaks say so)
        best = -1;
        best_turn = 0.0;
        return;
      }
      const cv::Point2d& c = r.points[static_cast<size_t>(best)];
      f.corners.push_back(Eigen::Vector2d(c.x / (1000 * ppm) - view.zone_width / 2,
                                          c.y / (1000 * ppm) - view.zone_height / 2));
      const int x = std::clamp(cvRound(c.x), 0, distance.cols - 1),
                y = std::clamp(cvRound(c.y), 0, distance.rows - 1);
      f.corner_distance_mm.push_back(distance.at<float>(y, x) / ppm);
      best = -1;
      best_turn = 0.0;
    };
    for (long i = first; i < last; ++i) {
      const cv::Point2d here = sampleAt(r, i);
      const cv::Point2d before = unit(here - sampleAt(r, i - window));
      const cv::Point2d after = unit(sampleAt(r, i + window) - here);
      const double turn = std::acos(std::clamp(before.dot(after), -1.0, 1.0));
      if (turn >= min_turn) {
        if (turn > best_turn) {
          best_turn = turn;
          best = i;
        }
      } else {
        closeCorner();
      }
    }
    closeCorner();

    // Overshoot past the ends of an open stroke.
    if (!r.closed) {
      const double search_px = config.overshoot_search_mm * ppm;
      const double half_px = config.overshoot_probe_half_width_mm * ppm;
      const long back = std::max(1L, std::lround(1.0 * ppm / step_px));  // the direction over the last 1 mm
      const cv::Point2d end = r.points.back(), start = r.points.front();
      f.end_overshoot_mm =
          std::max(0.0, inkPastEnd(ink, labels, f.stroke + 1, end, unit(end - sampleAt(r, n - 1 - back)),
                                   half_px, search_px) /
                                ppm -
                            half_pen_width_mm);
      f.start_overshoot_mm = std::max(0.0, inkPastEnd(ink, labels, f.stroke + 1, start,
                                                      unit(start - sampleAt(r, back)), half_px, search_px) /
                                                   ppm -
                                               half_pen_width_mm);
      overshoot_sum += f.end_overshoot_mm + f.start_overshoot_mm;
      overshoot_count += 2;
      summary.max_overshoot_mm =
          std::max({summary.max_overshoot_mm, f.end_overshoot_mm, f.start_overshoot_mm});
    }

    summary.length_mm += f.length_mm;
    summary.breaks += f.breaks;
    summary.missing_mm += f.missing_mm;
    summary.longest_break_mm = std::max(summary.longest_break_mm, f.longest_break_mm);
    landing_sum += f.landing_missing_mm;
    for (const double d : f.corner_distance_mm) {
      ++summary.corners;
      corner_sum += d;
      summary.max_corner_distance_mm = std::max(summary.max_corner_distance_mm, d);
    }
    summary.strokes.push_back(std::move(f));
  }
  if (!summary.strokes.empty()) summary.landing_missing_mm = landing_sum / summary.strokes.size();
  if (summary.corners > 0) summary.mean_corner_distance_mm = corner_sum / summary.corners;
  if (overshoot_count > 0) summary.mean_overshoot_mm = overshoot_sum / overshoot_count;
  if (summary.length_mm > 0) summary.missing_fraction = summary.missing_mm / summary.length_mm;
  return summary;
}

double halfLineWidthMm(const DrawingImage& drawing, const FrontView& view) {
  if (drawing.ink.empty() || drawing.centre_line.empty()) return 0.0;
  const int line = cv::countNonZero(drawing.centre_line);
  return line > 0 ? cv::countNonZero(drawing.ink) / static_cast<double>(line) / view.px_per_mm / 2 : 0.0;
}

cv::Mat breaksPicture(const DrawingImage& expected, const DrawingImage& drawn, const cv::Mat& missing,
                      const FrontView& view, double tolerance_mm) {
  cv::Mat picture(view.size(), CV_8UC3, cv::Scalar(255, 255, 255));
  if (!expected.ink.empty()) picture.setTo(cv::Scalar(215, 215, 215), expected.ink);
  if (!drawn.ink.empty()) {
    picture.setTo(cv::Scalar(40, 40, 40), drawn.ink);
    if (!expected.centre_line.empty()) {
      // Ink farther than the tolerance from every expected line: extra.
      cv::Mat off_line, distance;
      cv::compare(expected.centre_line, 0, off_line, cv::CMP_EQ);
      cv::distanceTransform(off_line, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
      cv::Mat far = distance > tolerance_mm * view.px_per_mm;
      picture.setTo(cv::Scalar(220, 80, 0), far & drawn.ink);
    }
  }
  if (!missing.empty()) picture.setTo(cv::Scalar(0, 0, 230), missing);
  return picture;
}

}  // namespace baxter
