#include "planning/stroke_extraction.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>
#include <stdexcept>

#include "io/text_file.h"
#include "planning/skeleton_graph.h"

namespace baxter {
namespace {

// The size an image's header tells, for PNG, JPEG and BMP; zero when the
// format is another or the header is cut.
// Whether the bytes start as PNG, JPEG, BMP, TIFF, PNM (PBM, PGM, PPM,
// PAM) or WebP do.
bool isDrawingImageFormat(const std::vector<unsigned char>& b) {
  auto starts = [&](std::initializer_list<unsigned char> magic, size_t at = 0) {
    if (b.size() < at + magic.size()) return false;
    return std::equal(magic.begin(), magic.end(), b.begin() + static_cast<long>(at));
  };
  // OpenCV tries its decoders in turn, each by its own signature: bytes
  // that pass the check here but fail the format's own decoder's (a PNM
  // without the white space after its magic) go on to the next decoders,
  // and GDCM's signature sits at byte 128, where any of these can have it
  // (a fuzzed "P4" with "DICM" there aborted the program in GDCM). So the
  // PNM check is OpenCV's own, and DICOM's signature is refused anywhere.
  if (starts({'D', 'I', 'C', 'M'}, 128)) return false;
  return starts({0x89, 'P', 'N', 'G'}) || starts({0xFF, 0xD8, 0xFF}) || starts({'B', 'M'}) ||
         starts({'I', 'I', 0x2A, 0x00}) || starts({'M', 'M', 0x00, 0x2A}) ||
         (b.size() >= 3 && b[0] == 'P' && b[1] >= '1' && b[1] <= '7' && std::isspace(b[2])) ||
         (starts({'R', 'I', 'F', 'F'}) && starts({'W', 'E', 'B', 'P'}, 8));
}

cv::Size headerSize(const std::vector<unsigned char>& b) {
  auto be32 = [&](size_t i) {
    return static_cast<long>(b[i]) << 24 | static_cast<long>(b[i + 1]) << 16 | b[i + 2] << 8 | b[i + 3];
  };
  auto le32 = [&](size_t i) {
    return static_cast<long>(b[i + 3]) << 24 | static_cast<long>(b[i + 2]) << 16 | b[i + 1] << 8 | b[i];
  };
  auto clamp = [](long v) { return static_cast<int>(std::min(std::abs(v), 1L << 30)); };
  if (b.size() >= 24 && b[0] == 0x89 && b[1] == 'P' && b[2] == 'N' && b[3] == 'G') {
    return {clamp(be32(16)), clamp(be32(20))};
  }
  if (b.size() >= 26 && b[0] == 'B' && b[1] == 'M') return {clamp(le32(18)), clamp(le32(22))};
  if (b.size() >= 4 && b[0] == 0xFF && b[1] == 0xD8) {
    // JPEG: segments by their lengths up to a start of frame (SOF0 to SOF15
    // but DHT, JPG and DAC).
    size_t i = 2;
    while (i + 9 < b.size()) {
      if (b[i] != 0xFF) break;
      const unsigned char marker = b[i + 1];
      if (marker == 0xFF) {
        ++i;
        continue;
      }
      if (marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC) {
        return {b[i + 7] << 8 | b[i + 8], b[i + 5] << 8 | b[i + 6]};
      }
      const size_t length = static_cast<size_t>(b[i + 2] << 8 | b[i + 3]);
      if (length < 2) break;
      i += 2 + length;
    }
  }
  return {0, 0};
}

void requireImageSize(const cv::Size& size, const StrokeExtractionConfig& config,
                      const std::string& source_name) {
  if (size.width > config.max_image_side || size.height > config.max_image_side ||
      static_cast<double>(size.width) * size.height > static_cast<double>(config.max_input_pixels)) {
    char bound[32];
    std::snprintf(bound, sizeof bound, "%.0f", config.max_input_pixels / 1e6);
    throw std::runtime_error(source_name + ": the image of " + std::to_string(size.width) + " x " +
                             std::to_string(size.height) + " px is larger than " +
                             std::to_string(config.max_image_side) + " px a side or " + bound +
                             " Mpx; reduce it first");
  }
}

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Grey levels of any image OpenCV reads: colour to grey, transparency over
// white paper, deeper pixels scaled to 8 bits.
cv::Mat greyImage(const cv::Mat& image) {
  cv::Mat eight_bit = image;
  if (image.depth() != CV_8U) {
    double scale = 1.0;
    if (image.depth() == CV_16U) scale = 255.0 / 65535.0;
    if (image.depth() == CV_32F || image.depth() == CV_64F) scale = 255.0;
    image.convertTo(eight_bit, CV_8U, scale);
  }
  cv::Mat grey;
  switch (eight_bit.channels()) {
    case 1:
      grey = eight_bit;
      break;
    case 3:
      cv::cvtColor(eight_bit, grey, cv::COLOR_BGR2GRAY);
      break;
    case 4: {
      std::vector<cv::Mat> channels;
      cv::split(eight_bit, channels);
      cv::Mat colour, alpha;
      cv::merge(std::vector<cv::Mat>{channels[0], channels[1], channels[2]}, colour);
      cv::cvtColor(colour, grey, cv::COLOR_BGR2GRAY);
      channels[3].convertTo(alpha, CV_32F, 1.0 / 255.0);
      cv::Mat grey_f;
      grey.convertTo(grey_f, CV_32F);
      grey_f = grey_f.mul(alpha) + 255.0f * (1.0f - alpha);
      grey_f.convertTo(grey, CV_8U);
      break;
    }
    default:
      throw std::runtime_error("unsupported number of channels " + std::to_string(eight_bit.channels()));
  }
  return grey;
}

// The skeleton graph traced into long strokes (planning/skeleton_graph.h):
// junctions merged, spurs dropped, pass-through nodes dissolved, then pieces
// joined at junctions by their straightest continuation. Every edge is used
// exactly once.
std::vector<std::vector<Eigen::Vector2d>> traceSkeleton(const cv::Mat& skeleton, double line_width_px,
                                                        const StrokeExtractionConfig& config) {
  // Thick lines crossing at an angle a leave a bridge of about w / sin(a):
  // twice the width takes crossings down to 30 degrees.
  const double merge_length = config.junction_merge_px > 0 ? config.junction_merge_px : 2 * line_width_px;
  const double spur_length =
      config.spur_length_px > 0 ? config.spur_length_px : std::max(3.0, 2.0 * line_width_px);
  // Far enough along each branch to see past the junction's blur, near
  // enough that a curve still points where it goes on.
  const int direction_reach = static_cast<int>(std::max(3.0, 1.5 * line_width_px));
  SkeletonGraph graph(skeleton);
  graph.mergeJunctions(merge_length);
  graph.pruneSpurs(spur_length);
  graph.joinPassThroughNodes();
  graph.pairBranches(direction_reach);
  return graph.strokes(config.speck_length_px);
}

// The thesis's two steps: external contours, erased, then the rest.
std::vector<std::vector<Eigen::Vector2d>> traceThesisContours(const cv::Mat& skeleton) {
  std::vector<std::vector<cv::Point>> external, internal;
  cv::findContours(skeleton, external, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  cv::Mat remaining = skeleton.clone();
  cv::drawContours(remaining, external, -1, cv::Scalar(0), 1);
  cv::findContours(remaining, internal, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);
  std::vector<std::vector<Eigen::Vector2d>> strokes;
  for (const auto* contours : {&external, &internal}) {
    for (const auto& contour : *contours) {
      std::vector<Eigen::Vector2d> stroke;
      for (const cv::Point& p : contour) stroke.emplace_back(p.x, p.y);
      if (stroke.size() > 1) stroke.push_back(stroke.front());  // a contour is a closed chain
      strokes.push_back(std::move(stroke));
    }
  }
  return strokes;
}

// The pixel path averaged along itself over +-2 pixels: the staircase of a
// digital curve (half a pixel either way) shrinks to a fraction of that, so
// that Douglas-Peucker follows the curve and not its pixels. Open ends stay
// where they are; corners are put back from the raw pixels afterwards.
constexpr int kSmoothingReach = 2;  // pixels along the path either way

std::vector<Eigen::Vector2d> smoothAlong(const std::vector<Eigen::Vector2d>& path) {
  const int reach = kSmoothingReach;
  const int n = static_cast<int>(path.size());
  const bool closed = n > 3 && (path.front() - path.back()).norm() == 0;
  std::vector<Eigen::Vector2d> smooth(path);
  if (n < 3) return smooth;
  const int ring = closed ? n - 1 : n;
  for (int i = 0; i < ring; ++i) {
    const int r = closed ? reach : std::min({reach, i, n - 1 - i});
    if (r == 0) continue;
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (int k = -r; k <= r; ++k) sum += path[((i + k) % ring + ring) % ring];
    smooth[i] = sum / (2 * r + 1);
  }
  if (closed) smooth.back() = smooth.front();
  return smooth;
}

// Douglas-Peucker through OpenCV, as indices into the path (so that corners
// can be refined from its pixels). A closed path is cut at its start and at
// the point farthest from it, so that the start stays a vertex.
std::vector<size_t> simplify(const std::vector<Eigen::Vector2d>& path, double tolerance) {
  std::vector<size_t> indices;
  if (path.size() < 3 || tolerance <= 0) {
    for (size_t i = 0; i < path.size(); ++i) indices.push_back(i);
    return indices;
  }
  // OpenCV returns a subset of the points, in order and unchanged: walking
  // the path finds their indices.
  auto simplifyRange = [&](size_t begin, size_t end) {
    std::vector<cv::Point2f> points, kept;
    for (size_t i = begin; i < end; ++i) {
      points.emplace_back(static_cast<float>(path[i].x()), static_cast<float>(path[i].y()));
    }
    cv::approxPolyDP(points, kept, tolerance, false);
    size_t i = 0;
    for (const cv::Point2f& p : kept) {
      while (i < points.size() && points[i] != p) ++i;
      if (i == points.size()) break;
      if (indices.empty() || indices.back() != begin + i) indices.push_back(begin + i);
    }
  };
  const bool closed = (path.front() - path.back()).norm() == 0;
  if (!closed) {
    simplifyRange(0, path.size());
    return indices;
  }
  size_t far = 0;
  for (size_t i = 0; i < path.size(); ++i) {
    if ((path[i] - path[0]).squaredNorm() > (path[far] - path[0]).squaredNorm()) far = i;
  }
  if (far == 0) return {0};
  simplifyRange(0, far + 1);
  simplifyRange(far, path.size());
  return indices;
}

// A straight line fitted to pixels (their principal axis), with the largest
// distance of a pixel from it.
struct FittedLine {
  Eigen::Vector2d point = Eigen::Vector2d::Zero(), direction = Eigen::Vector2d::Zero();
  double largest_distance = 1e300;
};

FittedLine fitLine(const std::vector<Eigen::Vector2d>& path, size_t from, size_t to) {
  FittedLine line;
  if (to < from + 1) return line;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (size_t i = from; i <= to; ++i) mean += path[i];
  mean /= static_cast<double>(to - from + 1);
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (size_t i = from; i <= to; ++i) scatter += (path[i] - mean) * (path[i] - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(scatter);
  line.point = mean;
  line.direction = solver.eigenvectors().col(1);
  const Eigen::Vector2d normal = solver.eigenvectors().col(0);
  line.largest_distance = 0;
  for (size_t i = from; i <= to; ++i) {
    line.largest_distance = std::max(line.largest_distance, std::abs(normal.dot(path[i] - mean)));
  }
  return line;
}

// Thinning rounds the corner of a thick line over a few short segments,
// and pulls an acute tip back by most of a line width; the corner the pen
// should draw is where the two straight sides meet. Each long, straight
// segment gets a line fitted to its own pixels (ends trimmed, where the
// corners bend them); where two such lines turn by 30 degrees or more with
// at most a short run between, their intersection replaces the run. The
// fitted lines also put plain corners at sub-pixel accuracy.
std::vector<Eigen::Vector2d> restoreCorners(const std::vector<Eigen::Vector2d>& path,
                                            const std::vector<Eigen::Vector2d>& smooth,
                                            const std::vector<size_t>& index, double line_width_px) {
  std::vector<Eigen::Vector2d> vertices;
  for (size_t i : index) vertices.push_back(smooth[i]);
  const bool closed = index.size() > 3 && (path[index.front()] - path[index.back()]).norm() == 0;
  const size_t segments = index.size() - 1;
  const size_t vertex_count = closed ? segments : index.size();  // on a loop the last vertex is the first
  if (segments < 2) return vertices;
  const double w = line_width_px;
  std::vector<FittedLine> lines(segments);
  std::vector<bool> straight(segments, false);
  std::vector<double> chord(segments);
  // Sides are longer than the rounding of thinning and of the smoothing.
  const double side = std::max(2 * w, 3.0 * kSmoothingReach);
  for (size_t s = 0; s < segments; ++s) {
    chord[s] = (path[index[s + 1]] - path[index[s]]).norm();
    if (chord[s] < side) continue;
    const size_t span = index[s + 1] - index[s];
    const size_t trim =
        std::min(static_cast<size_t>(std::max(std::ceil(w), static_cast<double>(kSmoothingReach))), span / 4);
    lines[s] = fitLine(path, index[s] + trim, index[s + 1] - trim);
    if (lines[s].direction.dot(path[index[s + 1]] - path[index[s]]) < 0) lines[s].direction *= -1;
    // A digital straight line strays half a pixel from its axis; an arc of
    // that length bows further.
    straight[s] = lines[s].largest_distance <= 0.75;
  }
  std::vector<bool> removed(vertex_count, false);
  for (size_t a = 0; a < segments; ++a) {
    if (!straight[a]) continue;
    // The next straight segment b, with only short ones between.
    size_t b = a, steps = 0;
    double run = 0;
    bool found = false;
    while (++steps < segments) {
      b = (b + 1) % segments;
      if (!closed && b <= a) break;
      if (straight[b]) {
        found = true;
        break;
      }
      if (chord[b] >= side) break;  // a long curved piece: not a corner
      run += chord[b];
    }
    // The run: thinning's rounding, and the smoothing's own on both sides.
    if (!found || b == a || run > 3 * w + 2 * kSmoothingReach) continue;
    // A corner's sides are long beside its rounding; a circle's chords are
    // not (and turn as much over a few of them).
    if (chord[a] < 2 * run || chord[b] < 2 * run) continue;
    const Eigen::Vector2d da = lines[a].direction, db = lines[b].direction;
    const double turn = std::acos(std::clamp(da.dot(db), -1.0, 1.0));
    if (turn < 30.0 * M_PI / 180.0 || turn > 170.0 * M_PI / 180.0) continue;
    // lines[a].point + s da = lines[b].point + t db
    Eigen::Matrix2d m;
    m << da, -db;
    const Eigen::Vector2d st = m.inverse() * (lines[b].point - lines[a].point);
    const Eigen::Vector2d corner = lines[a].point + st.x() * da;
    // The run's vertices: a + 1 .. b (modulo on a loop).
    double nearest = 1e300;
    for (size_t v = a + 1;; ++v) {
      nearest = std::min(nearest, (vertices[v % vertex_count] - corner).norm());
      if (v % vertex_count == b % vertex_count) break;
    }
    // Thinning leaves a rounded corner within about a line width of where the
    // sides meet (an acute tip of 45 degrees 0.8 of one); a tight curve
    // between two straight pieces lies further inside.
    if (nearest > w + 1.0) continue;
    for (size_t v = a + 1;; ++v) {
      removed[v % vertex_count] = true;
      if (v % vertex_count == b % vertex_count) break;
    }
    removed[(a + 1) % vertex_count] = false;
    vertices[(a + 1) % vertex_count] = corner;
  }
  std::vector<Eigen::Vector2d> restored;
  for (size_t v = 0; v < vertex_count; ++v) {
    if (!removed[v]) restored.push_back(vertices[v]);
  }
  if (closed && !restored.empty()) restored.push_back(restored.front());
  return restored;
}

// Thinning bends the last pixels of a thick line towards a corner of its
// end: an end segment shorter than the line width that turns away from a
// much longer one is that hook, not part of the drawing.
void trimEndHooks(std::vector<Eigen::Vector2d>& path, double line_width_px) {
  if (path.size() < 3 || (path.front() - path.back()).norm() == 0) return;
  auto hook = [&](const Eigen::Vector2d& end, const Eigen::Vector2d& joint, const Eigen::Vector2d& next) {
    const Eigen::Vector2d tip = end - joint, line = joint - next;
    if (tip.norm() > line_width_px || line.norm() < 3 * tip.norm()) return false;
    return tip.normalized().dot(line.normalized()) < std::cos(25.0 * M_PI / 180.0);
  };
  if (hook(path[0], path[1], path[2])) path.erase(path.begin());
  const size_t n = path.size();
  if (n >= 3 && hook(path[n - 1], path[n - 2], path[n - 3])) path.pop_back();
}

// Shoelace area with y down: positive when the loop runs clockwise as seen.
double clockwiseArea(const std::vector<Eigen::Vector2d>& loop) {
  double area = 0;
  for (size_t i = 1; i < loop.size(); ++i) {
    area += loop[i - 1].x() * loop[i].y() - loop[i].x() * loop[i - 1].y();
  }
  return area / 2;
}

// The drawing conventions of the thesis's shapes for traced strokes too: a
// closed stroke starts at its topmost, then leftmost, point and runs
// clockwise as seen; an open one starts at its upper (then left) end.
void orient(std::vector<Eigen::Vector2d>& stroke) {
  auto before = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.y() < b.y() || (a.y() == b.y() && a.x() < b.x());
  };
  const bool closed = stroke.size() > 2 && (stroke.front() - stroke.back()).norm() == 0;
  if (!closed) {
    if (before(stroke.back(), stroke.front())) std::reverse(stroke.begin(), stroke.end());
    return;
  }
  stroke.pop_back();
  const size_t first = std::min_element(stroke.begin(), stroke.end(), before) - stroke.begin();
  std::rotate(stroke.begin(), stroke.begin() + first, stroke.end());
  stroke.push_back(stroke.front());
  if (clockwiseArea(stroke) < 0) std::reverse(stroke.begin(), stroke.end());
}

}  // namespace

RasterStrokes extractStrokes(const cv::Mat& image, const StrokeExtractionConfig& config,
                             const std::string& source_name) {
  if (image.empty()) throw std::runtime_error(source_name + ": the image is empty (no pixels)");
  if (config.threshold < 0 || config.threshold > 255) {
    throw std::runtime_error(source_name + ": the threshold must be a grey level in 0..255, not " +
                             std::to_string(config.threshold));
  }
  const std::pair<const char*, double> lengths[] = {{"spur_length_px", config.spur_length_px},
                                                    {"speck_length_px", config.speck_length_px},
                                                    {"junction_merge_px", config.junction_merge_px},
                                                    {"simplify_tolerance_px", config.simplify_tolerance_px}};
  for (const auto& [field, value] : lengths) {
    if (!std::isfinite(value) || std::abs(value) > 1e6) {
      throw std::runtime_error(source_name + ": " + field + " must be a number of pixels, not " +
                               std::to_string(value));
    }
  }
  if (config.max_image_pixels < 1) {
    throw std::runtime_error(source_name + ": max_image_pixels must be positive, not " +
                             std::to_string(config.max_image_pixels));
  }
  requireImageSize(image.size(), config, source_name);
  RasterStrokes result;
  result.image_size = image.size();
  auto start = Clock::now();
  cv::Mat grey;
  try {
    grey = greyImage(image);
  } catch (const std::exception& e) {
    throw std::runtime_error(source_name + ": " + e.what());
  }
  cv::Mat binary;
  cv::threshold(grey, binary, config.threshold, 255, cv::THRESH_BINARY_INV);
  const int ink = cv::countNonZero(binary);
  if (ink == 0) {
    throw std::runtime_error(source_name + ": no pixel is darker than the threshold " +
                             std::to_string(config.threshold) + ", so there is nothing to draw");
  }
  const double ink_fraction = static_cast<double>(ink) / static_cast<double>(binary.total());
  if (!(ink_fraction <= config.max_ink_fraction)) {
    char text[64];
    std::snprintf(text, sizeof text, "%.0f %% of the image is darker than the threshold (at most %.0f %%)",
                  100 * ink_fraction, 100 * config.max_ink_fraction);
    throw std::runtime_error(source_name + ": " + text + ": this is not a line drawing");
  }
  double scale = 1.0;  // input pixels per processed pixel
  if (static_cast<double>(binary.total()) > static_cast<double>(config.max_image_pixels)) {
    scale = std::sqrt(static_cast<double>(binary.total()) / config.max_image_pixels);
    const cv::Size reduced(std::max(1, static_cast<int>(binary.cols / scale)),
                           std::max(1, static_cast<int>(binary.rows / scale)));
    cv::Mat area;
    cv::resize(binary, area, reduced, 0, 0, cv::INTER_AREA);
    cv::threshold(area, binary, 0, 255, cv::THRESH_BINARY);
    scale = static_cast<double>(image.cols) / reduced.width;
  }
  result.processed_size = binary.size();
  result.ink = binary;
  result.input_px_per_processed_px = scale;
  cv::Mat padded;
  cv::copyMakeBorder(binary, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::Mat distance;
  cv::distanceTransform(padded, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  result.threshold_ms = millisecondsSince(start);

  start = Clock::now();
  cv::Mat skeleton;
  cv::ximgproc::thinning(padded, skeleton, cv::ximgproc::THINNING_GUOHALL);
  result.thinning_ms = millisecondsSince(start);

  start = Clock::now();
  // The distance to the paper at the centre line is half the width plus
  // half a pixel.
  std::vector<float> half_widths;
  for (int y = 0; y < skeleton.rows; ++y) {
    const uchar* row = skeleton.ptr<uchar>(y);
    for (int x = 0; x < skeleton.cols; ++x) {
      if (row[x]) half_widths.push_back(distance.at<float>(y, x));
    }
  }
  double line_width_px = 1.0;
  if (!half_widths.empty()) {
    std::nth_element(half_widths.begin(), half_widths.begin() + half_widths.size() / 2, half_widths.end());
    line_width_px = std::max(1.0, 2.0 * half_widths[half_widths.size() / 2] - 1.0);
  }
  result.line_width_px = line_width_px * scale;

  std::vector<std::vector<Eigen::Vector2d>> traced = config.tracing == StrokeTracing::kSkeletonGraph
                                                         ? traceSkeleton(skeleton, line_width_px, config)
                                                         : traceThesisContours(skeleton);
  for (auto& stroke : traced) {
    if (config.tracing == StrokeTracing::kSkeletonGraph) orient(stroke);
    std::vector<Eigen::Vector2d> simple;
    if (config.tracing == StrokeTracing::kSkeletonGraph) {
      const std::vector<Eigen::Vector2d> smooth = smoothAlong(stroke);
      simple = restoreCorners(stroke, smooth, simplify(smooth, config.simplify_tolerance_px), line_width_px);
      trimEndHooks(simple, line_width_px);
      orient(simple);
    } else {
      for (size_t i : simplify(stroke, config.simplify_tolerance_px)) simple.push_back(stroke[i]);
    }
    // Back to the input image's pixels: drop the padding, undo the reduction.
    for (Eigen::Vector2d& p : simple)
      p = (p - Eigen::Vector2d::Ones() + Eigen::Vector2d::Constant(0.5)) * scale -
          Eigen::Vector2d::Constant(0.5);
    result.strokes_px.push_back(std::move(simple));
  }
  result.tracing_ms = millisecondsSince(start);
  return result;
}

RasterStrokes extractStrokesFromBytes(const std::vector<unsigned char>& bytes,
                                      const StrokeExtractionConfig& config, const std::string& source_name) {
  if (bytes.empty()) throw std::runtime_error(source_name + ": the image file is empty");
  // Only the formats a drawing comes in reach OpenCV's decoders: the others
  // it links (DICOM through GDCM, JPEG 2000, OpenEXR, Radiance HDR, Sun
  // raster) are large parsers that no drawing needs, and GDCM crashed on a
  // fuzzed "image" of 100 bytes (tests/fuzz/regressions/image_fuzz).
  if (!isDrawingImageFormat(bytes)) {
    throw std::runtime_error(source_name +
                             ": not an image OpenCV can decode (PNG, JPEG, BMP, TIFF, PNM or WebP)");
  }
  requireImageSize(headerSize(bytes), config, source_name);
  cv::Mat image;
  try {
    image = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception&) {
    image.release();  // OpenCV's own size limits and broken files
  }
  if (image.empty()) {
    throw std::runtime_error(source_name +
                             ": not an image OpenCV can decode (PNG, JPEG, BMP, TIFF, PNM or WebP)");
  }
  return extractStrokes(image, config, source_name);
}

RasterStrokes extractStrokesFromFile(const std::string& path, const StrokeExtractionConfig& config) {
  try {
    requireRegularFile(path, "image", kMaxImageFileBytes);
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()).find("no such") == std::string::npos) throw;
    throw std::runtime_error(path + ": cannot read the image (no such file)");
  }
  std::ifstream in(path, std::ios::binary);
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                         std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) throw std::runtime_error(path + ": cannot read the image");
  return extractStrokesFromBytes(bytes, config, path);
}

namespace {

Eigen::Vector2d imageCentre(const RasterStrokes& raster) {
  return {(raster.image_size.width - 1) / 2.0, (raster.image_size.height - 1) / 2.0};
}

}  // namespace

StrokePlacement pixelPlacement(const RasterStrokes& raster, double metres_per_pixel,
                               const Eigen::Vector2d& centre) {
  return {metres_per_pixel, centre - metres_per_pixel * imageCentre(raster)};
}

Eigen::Matrix<double, 2, 3> processedPixelToSheet(const RasterStrokes& raster,
                                                  const StrokePlacement& placement) {
  const double k = raster.input_px_per_processed_px;
  Eigen::Matrix<double, 2, 3> map;
  map.leftCols<2>() = placement.scale * k * Eigen::Matrix2d::Identity();
  map.col(2) = placement.scale * Eigen::Vector2d::Constant(0.5 * k - 0.5) + placement.offset;
  return map;
}

std::vector<Stroke> pixelStrokesToSheet(const RasterStrokes& raster, double metres_per_pixel,
                                        const Eigen::Vector2d& centre) {
  // (p - c) r + centre rather than pixelPlacement's r p + offset: the same
  // map, and the planned strokes as they always were, to the last bit.
  const Eigen::Vector2d image_centre = imageCentre(raster);
  std::vector<Stroke> strokes;
  for (const auto& path : raster.strokes_px) {
    Stroke stroke;
    for (const Eigen::Vector2d& p : path)
      stroke.points.push_back((p - image_centre) * metres_per_pixel + centre);
    strokes.push_back(std::move(stroke));
  }
  return strokes;
}

}  // namespace baxter
