#include "evaluation/input_reference_image.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace baxter {

DrawingImage referenceImage(const InputReference& reference, const FrontView& view, double stroke_width_m) {
  if (!reference.isImage()) {
    SheetPolylines paths;
    for (const Stroke& stroke : reference.paths) paths.push_back(stroke.points);
    return pathImage(paths, view, stroke_width_m);
  }
  // Ink pixel to front-view pixel: the reference's map to the sheet, then
  // FrontView::pixel.
  const double px_per_m = 1000.0 * view.px_per_mm;
  Eigen::Matrix<double, 2, 3> front_from_ink = px_per_m * reference.sheet_from_pixel;
  front_from_ink.col(2) += px_per_m * Eigen::Vector2d(view.zone_width / 2, view.zone_height / 2);
  cv::Mat ink = reference.ink;
  // Interpolation samples a few pixels around each target: shrunk by more
  // than that, thin lines would fall between the samples. The ink is first
  // reduced to about the view's scale the way the extraction reduces an
  // image (a pixel is ink if any pixel it covers is), to a size that leaves
  // the warp enlarging a little, which loses nothing.
  const double scale = std::sqrt(std::abs(front_from_ink.leftCols<2>().determinant()));
  if (scale < 1.0) {
    const cv::Size reduced(std::max(1, static_cast<int>(std::floor(ink.cols * scale))),
                           std::max(1, static_cast<int>(std::floor(ink.rows * scale))));
    cv::Mat area;
    cv::resize(ink, area, reduced, 0, 0, cv::INTER_AREA);
    cv::threshold(area, ink, 0, 255, cv::THRESH_BINARY);
    // Reduced pixel q covers ink pixels around (q + 0.5) s - 0.5.
    const double sx = static_cast<double>(reference.ink.cols) / reduced.width;
    const double sy = static_cast<double>(reference.ink.rows) / reduced.height;
    Eigen::Matrix3d ink_from_reduced = Eigen::Matrix3d::Identity();
    ink_from_reduced(0, 0) = sx;
    ink_from_reduced(1, 1) = sy;
    ink_from_reduced(0, 2) = 0.5 * sx - 0.5;
    ink_from_reduced(1, 2) = 0.5 * sy - 0.5;
    front_from_ink = front_from_ink * ink_from_reduced;
  }
  cv::Mat map(2, 3, CV_64F);
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 3; ++c) map.at<double>(r, c) = front_from_ink(r, c);
  }
  cv::Mat warped;
  cv::warpAffine(ink, warped, map, view.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0));
  DrawingImage image;
  // Ink where at least half of the interpolated neighbourhood is.
  cv::threshold(warped, image.ink, 127, 255, cv::THRESH_BINARY);
  image.centre_line = centreLineOf(image.ink);
  image.length_line = image.centre_line;
  return image;
}

}  // namespace baxter
