#include "game/move_detection.h"

#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

namespace baxter {

const char* moveDetectionStatusName(MoveDetectionStatus status) {
  switch (status) {
    case MoveDetectionStatus::kFound:
      return "found";
    case MoveDetectionStatus::kNothing:
      return "nothing";
    case MoveDetectionStatus::kTooFaint:
      return "too faint";
    case MoveDetectionStatus::kTooSmall:
      return "too small";
    case MoveDetectionStatus::kTooLarge:
      return "too large";
    case MoveDetectionStatus::kOffBoard:
      return "off the board";
    case MoveDetectionStatus::kCellTaken:
      return "cell taken";
  }
  return "?";
}

int boardCellAt(const TicTacToeBoard& board, const Eigen::Vector2d& p) {
  const Eigen::Vector2d corner = board.centre - Eigen::Vector2d::Constant(board.size / 2);
  const double column = std::floor((p.x() - corner.x()) / board.cellSize());
  const double row = std::floor((p.y() - corner.y()) / board.cellSize());
  if (column < 0 || column > 2 || row < 0 || row > 2) return -1;
  return static_cast<int>(row) * 3 + static_cast<int>(column);
}

Eigen::Vector2d frontViewToSheet(const FrontView& view, const cv::Point2d& pixel) {
  return {pixel.x / (1000 * view.px_per_mm) - view.zone_width / 2,
          pixel.y / (1000 * view.px_per_mm) - view.zone_height / 2};
}

namespace {

// Pixels of the change masks above a threshold, the dots' corners blanked
// and slivers opened away.
cv::Mat changeMask(const cv::Mat& difference, int threshold, const FrontView& view, int sliver_px) {
  cv::Mat mask;
  cv::threshold(difference, mask, threshold, 255, cv::THRESH_BINARY);
  const int blank = static_cast<int>(std::lround(view.dot_blank_mm * view.px_per_mm));
  const cv::Size size = view.size();
  for (const cv::Point corner : {cv::Point(0, 0), cv::Point(size.width - 1, 0),
                                 cv::Point(size.width - 1, size.height - 1), cv::Point(0, size.height - 1)}) {
    cv::rectangle(mask, corner - cv::Point(blank, blank), corner + cv::Point(blank, blank), cv::Scalar(0),
                  cv::FILLED);
  }
  if (sliver_px > 1) {
    const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(sliver_px, sliver_px));
    cv::morphologyEx(mask, mask, cv::MORPH_OPEN, kernel);
  }
  return mask;
}

std::string cellName(int cell) { return std::to_string(cell + 1); }

}  // namespace

MoveDetection detectMove(const cv::Mat& before, const cv::Mat& after, const FrontView& view,
                         const TicTacToeBoard& board, const GameBoard& state,
                         const MoveDetectionConfig& config) {
  MoveDetection d;
  cv::Mat difference;
  cv::absdiff(before, after, difference);
  const double mm2_per_px = 1.0 / (view.px_per_mm * view.px_per_mm);
  const int sliver_px = static_cast<int>(std::lround(config.sliver_width_mm * view.px_per_mm)) | 1;
  d.difference = changeMask(difference, config.difference_threshold, view, sliver_px);
  cv::Canny(d.difference, d.edges, config.canny_low, config.canny_high, config.canny_aperture);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(d.edges, contours, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);

  const double scale = (view.px_per_mm / config.band_px_per_mm) * (view.px_per_mm / config.band_px_per_mm);
  const double min_area = config.min_contour_area_px * scale, max_area = config.max_contour_area_px * scale;
  const double cell_px = board.cellSize() * 1000 * view.px_per_mm;
  double largest = 0.0;           // of the contours that fit in a cell
  double largest_spanning = 0.0;  // of the others
  for (const std::vector<cv::Point>& contour : contours) {
    const cv::Rect box = cv::boundingRect(contour);
    const double area = cv::contourArea(contour);
    if (box.width > cell_px || box.height > cell_px) {  // no mark: a line's sliver or over several cells
      largest_spanning = std::max(largest_spanning, area);
      continue;
    }
    largest = std::max(largest, area);
    if (area < min_area || area > max_area) continue;
    const cv::Moments m = cv::moments(contour);
    if (m.m00 <= 0) continue;
    d.contour = contour;
    d.contour_area_px = area;
    d.centroid_px = {m.m10 / m.m00, m.m01 / m.m00};
    break;  // the first one, as the thesis
  }
  char text[200];
  if (d.contour.empty()) {
    const double evident_mm2 = cv::countNonZero(d.difference) * mm2_per_px;
    const double faint_mm2 =
        cv::countNonZero(changeMask(difference, config.faint_threshold, view, sliver_px)) * mm2_per_px;
    d.contour_area_px = largest;
    if (evident_mm2 >= config.min_change_area_mm2 && largest_spanning >= min_area && largest < min_area) {
      d.status = MoveDetectionStatus::kTooLarge;
      std::snprintf(text, sizeof text,
                    "the mark spreads over more than one cell (outline %.0f px): draw it inside one cell",
                    largest_spanning);
    } else if (evident_mm2 >= config.min_change_area_mm2 && largest > max_area) {
      d.status = MoveDetectionStatus::kTooLarge;
      std::snprintf(text, sizeof text,
                    "the mark is too large (outline %.0f px, at most %.0f): keep it well inside one cell",
                    largest, max_area);
    } else if (evident_mm2 >= config.min_change_area_mm2) {
      d.status = MoveDetectionStatus::kTooSmall;
      std::snprintf(text, sizeof text,
                    "the mark is too small or too thin (largest outline %.0f px, at least %.0f): draw it "
                    "bigger, with thicker lines",
                    largest, min_area);
    } else if (faint_mm2 >= config.min_change_area_mm2) {
      d.status = MoveDetectionStatus::kTooFaint;
      std::snprintf(text, sizeof text,
                    "the mark is too faint (%.0f mm2 changed, but not by %d grey levels): draw it darker, "
                    "with a thicker pen",
                    faint_mm2, config.difference_threshold);
    } else {
      d.status = MoveDetectionStatus::kNothing;
      std::snprintf(text, sizeof text, "no new mark was seen on the sheet");
    }
    d.message = text;
    return d;
  }
  d.centroid_sheet = frontViewToSheet(view, d.centroid_px);
  d.cell = boardCellAt(board, d.centroid_sheet);
  if (d.cell < 0) {
    d.status = MoveDetectionStatus::kOffBoard;
    std::snprintf(text, sizeof text,
                  "the mark is outside the board (at %.0f, %.0f mm): draw it in a free cell",
                  d.centroid_sheet.x() * 1000, d.centroid_sheet.y() * 1000);
    d.message = text;
  } else if (!state.isFree(d.cell)) {
    d.status = MoveDetectionStatus::kCellTaken;
    d.message = "the mark is in cell " + cellName(d.cell) + ", which already holds " +
                markName(state.cells[d.cell]) + ": draw it in a free cell";
  } else {
    d.status = MoveDetectionStatus::kFound;
  }
  return d;
}

cv::Mat detectionPicture(const cv::Mat& after, const MoveDetection& detection) {
  cv::Mat picture;
  cv::cvtColor(after, picture, cv::COLOR_GRAY2BGR);
  if (!detection.difference.empty()) picture.setTo(cv::Scalar(80, 80, 230), detection.difference);
  if (!detection.contour.empty()) {
    cv::drawContours(picture, std::vector<std::vector<cv::Point>>{detection.contour}, 0,
                     cv::Scalar(0, 170, 0), 2);
    cv::circle(picture, detection.centroid_px, 4, cv::Scalar(0, 170, 0), cv::FILLED);
    if (detection.cell >= 0) {
      cv::putText(picture, std::to_string(detection.cell + 1), detection.centroid_px + cv::Point2d(12, -12),
                  cv::FONT_HERSHEY_SIMPLEX, 0.8, cv::Scalar(0, 120, 0), 2);
    }
  }
  return picture;
}

}  // namespace baxter
