#include "vision/dot_tracker.h"

#include <visp3/blob/vpDot2.h>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpImageConvert.h>
#include <visp3/core/vpTrackingException.h>
#include <algorithm>
#include <cmath>
#include <list>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace baxter {

struct DotTracker::Impl {
  vpImage<unsigned char> image;
  std::array<vpDot2, 4> dots;
  cv::Mat grey;
};

DotTracker::DotTracker(DotTrackerConfig config) : impl_(std::make_unique<Impl>()), config_(config) {}
DotTracker::~DotTracker() = default;
DotTracker::DotTracker(DotTracker&&) noexcept = default;
DotTracker& DotTracker::operator=(DotTracker&&) noexcept = default;

void DotTracker::reset() { tracked_ = 0; }

std::array<Eigen::Vector2d, 4> orderClockwiseFromUpperLeft(const std::array<Eigen::Vector2d, 4>& points) {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : points) centre += p / 4.0;
  std::array<std::pair<double, Eigen::Vector2d>, 4> by_angle;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d d = points[i] - centre;
    by_angle[i] = {std::atan2(d.y(), d.x()), points[i]};  // increasing angle is clockwise (y down)
  }
  std::sort(by_angle.begin(), by_angle.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  // The upper-left one lies nearest the screen's upper-left diagonal; with
  // the sheet within ±45° of its nominal yaw it cannot be confused.
  int first = 0;
  double best = 1e9;
  for (int i = 0; i < 4; ++i) {
    const double off = std::abs(std::remainder(by_angle[i].first + 0.75 * M_PI, 2 * M_PI));
    if (off < best) {
      best = off;
      first = i;
    }
  }
  std::array<Eigen::Vector2d, 4> ordered;
  for (int i = 0; i < 4; ++i) ordered[i] = by_angle[(first + i) % 4].second;
  return ordered;
}

namespace {

double quadrilateralArea(const std::array<Eigen::Vector2d, 4>& p) {
  const std::array<Eigen::Vector2d, 4> q = orderClockwiseFromUpperLeft(p);
  double area = 0;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d& a = q[i];
    const Eigen::Vector2d& b = q[(i + 1) % 4];
    area += a.x() * b.y() - b.x() * a.y();
  }
  return std::abs(area) / 2;
}

}  // namespace

bool DotTracker::searchWholeImage() {
  Impl& r = *impl_;
  // The thesis's search: a reference dot with the expected features, and
  // every similar dot in the whole picture.
  vpDot2 reference;
  reference.setGraphics(false);
  reference.setComputeMoments(true);
  const double d = config_.expected_diameter_px;
  reference.setWidth(d);
  reference.setHeight(d);
  reference.setArea(M_PI * d * d / 4);
  reference.setGrayLevelMin(0);
  reference.setGrayLevelMax(static_cast<unsigned int>(config_.grey_level_max));
  reference.setSizePrecision(config_.size_precision);
  reference.setEllipsoidShapePrecision(config_.ellipsoid_shape_precision);
  reference.setGrayLevelPrecision(0.8);
  std::list<vpDot2> found;
  candidates_.clear();
  try {
    reference.searchDotsInArea(r.image, 0, 0, r.image.getWidth(), r.image.getHeight(), found);
  } catch (const vpException& e) {
    problem_ = std::string("the dot search failed: ") + e.getMessage();
    return false;
  }
  std::vector<vpDot2> candidates(found.begin(), found.end());
  for (const vpDot2& candidate : candidates)
    candidates_.emplace_back(candidate.getCog().get_u(), candidate.getCog().get_v());
  if (candidates.size() < 4) {
    problem_ = "found " + std::to_string(candidates.size()) + " of the 4 dots";
    return false;
  }
  if (candidates.size() > static_cast<size_t>(config_.max_candidates)) {
    problem_ = "found " + std::to_string(candidates.size()) + " dot-like blobs, too many to tell the 4 dots";
    return false;
  }
  // The dots mark the corners of the drawing zone: of all candidates, the
  // four that span the largest quadrilateral.
  std::array<int, 4> best{};
  double best_area = -1;
  const int n = static_cast<int>(candidates.size());
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      for (int c = b + 1; c < n; ++c)
        for (int e = c + 1; e < n; ++e) {
          std::array<Eigen::Vector2d, 4> p;
          const int index[4] = {a, b, c, e};
          for (int i = 0; i < 4; ++i) {
            const vpImagePoint cog = candidates[index[i]].getCog();
            p[i] = Eigen::Vector2d(cog.get_u(), cog.get_v());
          }
          const double area = quadrilateralArea(p);
          if (area > best_area) {
            best_area = area;
            best = {a, b, c, e};
          }
        }
  std::array<Eigen::Vector2d, 4> centres;
  for (int i = 0; i < 4; ++i) {
    const vpImagePoint cog = candidates[best[i]].getCog();
    centres[i] = Eigen::Vector2d(cog.get_u(), cog.get_v());
  }
  dots_ = orderClockwiseFromUpperLeft(centres);
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      if (centres[j] == dots_[i]) r.dots[i] = candidates[best[j]];
    }
    r.dots[i].setGraphics(false);
  }
  return true;
}

bool DotTracker::trackAroundLastPositions() {
  Impl& r = *impl_;
  std::array<Eigen::Vector2d, 4> centres;
  for (int i = 0; i < 4; ++i) {
    try {
      r.dots[i].track(r.image);
    } catch (const vpException&) {
      problem_ = "lost dot " + std::to_string(i + 1) + " of 4";
      return false;
    }
    const vpImagePoint cog = r.dots[i].getCog();
    centres[i] = Eigen::Vector2d(cog.get_u(), cog.get_v());
  }
  dots_ = centres;
  return true;
}

int DotTracker::process(const cv::Mat& image) {
  Impl& r = *impl_;
  if (image.empty()) {
    problem_ = "empty picture";
    tracked_ = 0;
    return 0;
  }
  if (image.channels() == 3) {
    cv::cvtColor(image, r.grey, cv::COLOR_BGR2GRAY);
  } else {
    r.grey = image;
  }
  vpImageConvert::convert(r.grey, r.image);
  problem_.clear();
  const bool ok = tracked_ == 4 ? trackAroundLastPositions() : false;
  if (ok) {
    tracked_ = 4;
  } else {
    tracked_ = searchWholeImage() ? 4 : 0;
  }
  return tracked_;
}

}  // namespace baxter
