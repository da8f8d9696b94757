#include "evaluation/missing_stretches.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace baxter {

namespace {

// A polyline with the length along it at each of its points.
struct Measured {
  std::vector<Eigen::Vector2d> points;
  std::vector<double> along;  // m
  double length() const { return along.empty() ? 0.0 : along.back(); }

  // The point at s along it (clamped to its ends).
  Eigen::Vector2d at(double s) const {
    if (s <= 0) return points.front();
    if (s >= length()) return points.back();
    const size_t i = static_cast<size_t>(std::upper_bound(along.begin(), along.end(), s) - along.begin());
    const double span = along[i] - along[i - 1];
    const double t = span > 0 ? (s - along[i - 1]) / span : 0.0;
    return points[i - 1] + t * (points[i] - points[i - 1]);
  }

  // The stretch from a to b (0 <= a < b <= length): its end points and the
  // points between them.
  void append(double a, double b, std::vector<Eigen::Vector2d>& out) const {
    out.push_back(at(a));
    for (size_t i = 0; i < points.size(); ++i) {
      if (along[i] > a && along[i] < b) out.push_back(points[i]);
    }
    out.push_back(at(b));
  }
};

Measured measure(const std::vector<Eigen::Vector2d>& path) {
  Measured m;
  for (const Eigen::Vector2d& p : path) {
    if (!m.points.empty() && (p - m.points.back()).norm() == 0.0) continue;
    m.along.push_back(m.points.empty() ? 0.0 : m.along.back() + (p - m.points.back()).norm());
    m.points.push_back(p);
  }
  return m;
}

struct Run {
  double from = 0.0, to = 0.0;  // m along the stroke
  double missing = 0.0;         // m of it missing
};

}  // namespace

std::vector<MissingStretch> missingStretches(const SheetPolylines& strokes, const cv::Mat& ink,
                                             const FrontView& view, const MissingStretchConfig& config) {
  std::vector<MissingStretch> out;
  const cv::Size size = view.size();
  cv::Mat distance;  // px to the nearest ink; everywhere far without any
  if (!ink.empty() && cv::countNonZero(ink) > 0) {
    cv::Mat no_ink;
    cv::compare(ink, 0, no_ink, cv::CMP_EQ);
    cv::distanceTransform(no_ink, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  }
  const double tolerance_px = config.tolerance_mm * view.px_per_mm;
  auto missingAt = [&](const Eigen::Vector2d& p) {
    if (view.blanked(p)) return false;
    if (distance.empty()) return true;
    const cv::Point2d q = view.pixel(p);
    const int x = cvRound(q.x), y = cvRound(q.y);
    if (x < 0 || y < 0 || x >= size.width || y >= size.height) return false;  // not in the view: unseen
    return distance.at<float>(y, x) > tolerance_px;
  };
  const double step = std::max(1e-5, config.step_mm / 1000.0);
  const double min_length = config.min_length_mm / 1000.0, join_gap = config.join_gap_mm / 1000.0;
  const double overlap = config.overlap_mm / 1000.0;

  for (size_t k = 0; k < strokes.size(); ++k) {
    const Measured stroke = measure(strokes[k]);
    const double length = stroke.length();
    if (stroke.points.size() < 2 || length <= 0) continue;
    const bool closed = (stroke.points.front() - stroke.points.back()).norm() <= 1e-3;
    // The missing runs, each sample standing for the step about it.
    std::vector<Run> runs;
    const long samples = static_cast<long>(std::ceil(length / step)) + 1;
    bool in_run = false;
    for (long i = 0; i < samples; ++i) {
      const double s = std::min(length, i * step);
      const bool missing = missingAt(stroke.at(s));
      if (missing && !in_run) runs.push_back({s, s, 0.0});
      if (missing) {
        runs.back().to = s;
        runs.back().missing += (i == 0 || i == samples - 1) ? step / 2 : step;
      }
      in_run = missing;
    }
    if (runs.empty()) continue;
    // A closed stroke's last run goes on into its first.
    if (closed && runs.size() > 1 && runs.front().from <= 0 && runs.back().to >= length) {
      runs.front().from = runs.back().from - length;
      runs.front().missing += runs.back().missing;
      runs.pop_back();
    }
    // Joined across short gaps (the inked length between two runs: the
    // samples between them).
    std::vector<Run> joined;
    for (const Run& run : runs) {
      if (!joined.empty() && run.from - joined.back().to - step < join_gap) {
        joined.back().to = run.to;
        joined.back().missing += run.missing;
      } else {
        joined.push_back(run);
      }
    }
    if (closed && joined.size() > 1 && joined.front().from + length - joined.back().to - step < join_gap) {
      joined.front().from = joined.back().from - length;
      joined.front().missing += joined.back().missing;
      joined.pop_back();
    }
    for (Run run : joined) {
      if (run.missing < min_length) continue;
      run.from -= overlap;
      run.to += overlap;
      MissingStretch stretch;
      stretch.stroke = static_cast<int>(k);
      stretch.missing_mm = run.missing * 1000;
      if (run.to - run.from >= length) {  // all of it
        run.from = 0;
        run.to = length;
      } else if (!closed) {
        run.from = std::max(0.0, run.from);
        run.to = std::min(length, run.to);
      } else if (run.from < 0) {  // round the first point: from the end on
        run.from += length;
        run.to += length;
      }
      stretch.from_mm = run.from * 1000;
      stretch.to_mm = run.to * 1000;
      if (run.to <= length) {
        stroke.append(run.from, run.to, stretch.path);
      } else {
        stroke.append(run.from, length, stretch.path);
        std::vector<Eigen::Vector2d> rest;
        stroke.append(0.0, run.to - length, rest);
        stretch.path.insert(stretch.path.end(), rest.begin() + 1, rest.end());
      }
      out.push_back(std::move(stretch));
    }
  }
  return out;
}

SheetPolylines stretchPaths(const std::vector<MissingStretch>& stretches) {
  SheetPolylines paths;
  paths.reserve(stretches.size());
  for (const MissingStretch& s : stretches) paths.push_back(s.path);
  return paths;
}

}  // namespace baxter
