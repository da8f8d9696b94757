// Strokes from a raster image (METHOD.md §4.1): grey, binary threshold,
// Guo-Hall thinning, then either the thesis's two-step contours or (the
// default) a trace of the skeleton as a graph, so that every piece of line
// is drawn exactly once.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "planning/stroke.h"

namespace baxter {

// How the skeleton becomes strokes.
enum class StrokeTracing {
  // End points and junctions found, pieces between them traced once, pieces
  // meeting at a junction joined by their straightest continuation.
  kSkeletonGraph,
  // The thesis: external contours of the skeleton, removed, then the
  // remaining (internal) ones. An open line comes out there and back.
  kThesisContours,
};

// Parameters of the raster stage, in pixels of the input image.
struct StrokeExtractionConfig {
  int threshold = 70;  // grey level; darker pixels are lines
  StrokeTracing tracing = StrokeTracing::kSkeletonGraph;
  // Branches that end freely and are shorter than this are thinning spurs
  // and dropped; zero or less: twice the measured line width.
  double spur_length_px = 0.0;
  // Isolated pieces shorter than this are specks and dropped.
  double speck_length_px = 2.0;
  // Junctions closer than this are one junction (thinning splits a crossing
  // into two); zero or less: twice the measured line width.
  double junction_merge_px = 0.0;
  // Douglas-Peucker tolerance of the simplified polylines (after the pixel
  // path is smoothed along itself).
  double simplify_tolerance_px = 0.5;
  // Larger images are reduced to this many pixels before thinning; the
  // reduction keeps every line (a pixel is dark if any pixel it covers is).
  long max_image_pixels = 2048L * 2048L;
  // Larger inputs are refused before decoding when their header tells the
  // size (PNG, JPEG, BMP), after it otherwise: a drawing needs far fewer
  // pixels, and decoding more could take gigabytes.
  int max_image_side = 8000;
  long max_input_pixels = 40L * 1000L * 1000L;
  // An image with more of its pixels dark than this is a photograph or a
  // filled area, not lines (all black would become one line across it).
  double max_ink_fraction = 0.5;
};

// The most bytes an image file may hold.
constexpr std::uintmax_t kMaxImageFileBytes = 256u << 20;

// The strokes of an image, in its pixel coordinates: u right, v down, the
// centre of pixel (u, v) at integer (u, v).
struct RasterStrokes {
  std::vector<std::vector<Eigen::Vector2d>> strokes_px;
  cv::Size image_size;         // px, of the input image
  cv::Size processed_size;     // px, after any reduction
  double line_width_px = 0.0;  // measured on the binary image, input pixels
  // The binary image the thinning saw (255 ink on 0, processed_size): the
  // input's own drawing, as the reference of what is drawn from it.
  cv::Mat ink;
  // Input pixels per processed pixel (1 unless reduced): processed pixel q
  // is input pixel (q + 0.5) * input_px_per_processed_px - 0.5.
  double input_px_per_processed_px = 1.0;
  double threshold_ms = 0.0;  // measured stage times
  double thinning_ms = 0.0;
  double tracing_ms = 0.0;
  // Whether the image was reduced before thinning.
  bool downscaled() const { return processed_size != image_size; }
};

// The strokes of an image (grey or colour). Throws std::runtime_error naming
// source_name when the image is empty, larger than the config's bounds,
// has no pixel darker than the threshold or too many, or a parameter is out
// of range.
RasterStrokes extractStrokes(const cv::Mat& image, const StrokeExtractionConfig& config,
                             const std::string& source_name);

// The same for an encoded image (a file's bytes); throws naming source_name
// when the bytes are empty, not an image OpenCV can decode, or their header
// tells a size beyond the config's bounds.
RasterStrokes extractStrokesFromBytes(const std::vector<unsigned char>& bytes,
                                      const StrokeExtractionConfig& config, const std::string& source_name);

// The same for an image file; throws naming the path when the file is
// missing, not a regular file of at most kMaxImageFileBytes, empty or not
// an image OpenCV can decode.
RasterStrokes extractStrokesFromFile(const std::string& path, const StrokeExtractionConfig& config);

// Pixel to sheet (the thesis's eq. 10): x = (u - (w - 1) / 2) r,
// y = (v - (h - 1) / 2) r, so that the image centre lands on centre (sheet
// frame, m); r in metres per pixel.
std::vector<Stroke> pixelStrokesToSheet(const RasterStrokes& raster, double metres_per_pixel,
                                        const Eigen::Vector2d& centre = Eigen::Vector2d::Zero());

// The placement pixelStrokesToSheet applies, input pixels to sheet metres.
StrokePlacement pixelPlacement(const RasterStrokes& raster, double metres_per_pixel,
                               const Eigen::Vector2d& centre = Eigen::Vector2d::Zero());

// The affine map from the processed pixels of raster.ink to sheet metres
// (sheet point = map * (u, v, 1)) for strokes placed from input pixels by
// placement: the reduction undone, then the placement.
Eigen::Matrix<double, 2, 3> processedPixelToSheet(const RasterStrokes& raster,
                                                  const StrokePlacement& placement);

}  // namespace baxter
