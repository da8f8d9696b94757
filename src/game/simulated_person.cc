#include "game/simulated_person.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace baxter {

namespace {

double uniform(std::mt19937_64& rng, double low, double high) {
  return std::uniform_real_distribution<double>(low, high)(rng);
}

// A pen path from a to b, bowed sideways by bow (m at its middle), with a
// slow tremor.
std::vector<Eigen::Vector2d> handLine(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double bow,
                                      double tremor, std::mt19937_64& rng) {
  const Eigen::Vector2d along = b - a;
  const Eigen::Vector2d across = Eigen::Vector2d(-along.y(), along.x()).normalized();
  const double phase = uniform(rng, 0, 2 * M_PI), frequency = uniform(rng, 2.0, 4.0);
  std::vector<Eigen::Vector2d> path;
  constexpr int kPoints = 40;
  for (int i = 0; i <= kPoints; ++i) {
    const double t = static_cast<double>(i) / kPoints;
    const double side = 4 * t * (1 - t) * bow + tremor * std::sin(2 * M_PI * frequency * t + phase);
    path.push_back(a + t * along + side * across);
  }
  return path;
}

}  // namespace

HandDrawnMark handDrawnMark(const TicTacToeBoard& board, int cell, Mark mark,
                            const SimulatedPersonConfig& config, std::mt19937_64& rng) {
  HandDrawnMark m;
  m.mark = mark;
  m.cell = cell;
  const double cell_side = board.cellSize();
  m.size = uniform(rng, config.min_size, config.max_size) * cell_side;
  m.stroke_width = uniform(rng, config.min_stroke_width, config.max_stroke_width);
  // Anywhere in the cell that keeps the ink off the board's lines: the
  // farthest ink, with the turn and the jitter below, is within 0.62 of the
  // mark's size from its centre (a big mark may still touch a line).
  const double reach = 0.62 * m.size + m.stroke_width / 2;
  const double room = std::max(0.0, cell_side / 2 - config.margin - reach);
  m.centre = board.cellCentre(cell / 3, cell % 3) +
             Eigen::Vector2d(uniform(rng, -room, room), uniform(rng, -room, room));
  const double turn = uniform(rng, -0.15, 0.15);
  const Eigen::Rotation2Dd rotation(turn);
  const double h = m.size / 2;
  if (mark == Mark::kCross) {
    auto corner = [&](double x, double y) {
      const Eigen::Vector2d jitter(uniform(rng, -0.05, 0.05) * m.size, uniform(rng, -0.05, 0.05) * m.size);
      return Eigen::Vector2d(m.centre + rotation * (Eigen::Vector2d(x, y) + jitter));
    };
    const Eigen::Vector2d a = corner(-h, -h), b = corner(h, h), c = corner(h, -h), d = corner(-h, h);
    m.strokes.push_back(handLine(a, b, uniform(rng, -0.05, 0.05) * m.size, 0.004 * m.size, rng));
    m.strokes.push_back(handLine(c, d, uniform(rng, -0.05, 0.05) * m.size, 0.004 * m.size, rng));
  } else {
    // An ellipse of the mark's mean size, a little irregular.
    const double aspect = std::sqrt(uniform(rng, 0.85, 1.15)), start = uniform(rng, 0, 2 * M_PI);
    const double sweep = 2 * M_PI + uniform(rng, -0.2, 0.45);  // a small gap or an overlap
    const double drift = uniform(rng, -0.08, 0.08);            // hand circles rarely close on themselves
    const double p2 = uniform(rng, 0, 2 * M_PI), p3 = uniform(rng, 0, 2 * M_PI);
    std::vector<Eigen::Vector2d> path;
    constexpr int kPoints = 120;
    for (int i = 0; i <= kPoints; ++i) {
      const double t = static_cast<double>(i) / kPoints, angle = start + sweep * t;
      const double r =
          h * (1 + drift * (t - 0.5) + 0.03 * std::sin(2 * angle + p2) + 0.02 * std::sin(3 * angle + p3));
      path.push_back(m.centre +
                     rotation * Eigen::Vector2d(r * std::cos(angle) * aspect, r * std::sin(angle) / aspect));
    }
    m.strokes.push_back(path);
  }
  return m;
}

cv::Mat handDrawnMarkMask(const HandDrawnMark& mark, const SheetInk& sheet, double darkness,
                          double width_scale) {
  cv::Mat mask = cv::Mat::zeros(sheet.inkImageSize(), CV_8UC1);
  constexpr int kShift = 3;
  const double px_per_m = sheet.inkPixelsPerMetre();
  for (const auto& stroke : mark.strokes) {
    for (size_t i = 1; i < stroke.size(); ++i) {
      // The pen's width swells and thins a little along the stroke.
      const double t = static_cast<double>(i) / stroke.size();
      const double width = mark.stroke_width * width_scale * (1 + 0.12 * std::sin(5 * t + mark.size * 1e3));
      const cv::Point2d a = sheet.inkPixel(stroke[i - 1]), b = sheet.inkPixel(stroke[i]);
      cv::line(mask, cv::Point(cvRound(a.x * (1 << kShift)), cvRound(a.y * (1 << kShift))),
               cv::Point(cvRound(b.x * (1 << kShift)), cvRound(b.y * (1 << kShift))), cv::Scalar(255),
               std::max(1, static_cast<int>(std::lround(width * px_per_m))), cv::LINE_AA, kShift);
    }
  }
  if (darkness < 1.0) mask.convertTo(mask, CV_8UC1, std::max(0.0, darkness));
  return mask;
}

SimulatedPerson::SimulatedPerson(SheetInk& sheet, const TicTacToeBoard& board,
                                 std::unique_ptr<MoveChooser> chooser, const SimulatedPersonConfig& config,
                                 std::uint64_t seed)
    : sheet_(sheet), board_(board), chooser_(std::move(chooser)), config_(config), rng_(seed) {}

const HandDrawnMark& SimulatedPerson::drawMark(int cell, Mark mark) {
  marks_.push_back(handDrawnMark(board_, cell, mark, config_, rng_));
  sheet_.addInk(handDrawnMarkMask(marks_.back(), sheet_, config_.darkness));
  return marks_.back();
}

void SimulatedPerson::moveSheet() {
  const Eigen::Vector2d shift(uniform(rng_, -1, 1) * config_.max_sheet_shift,
                              uniform(rng_, -1, 1) * config_.max_sheet_shift);
  sheet_.moveSheetInPlane(shift, uniform(rng_, -1, 1) * config_.max_sheet_rotation);
}

void SimulatedPerson::waitForMove(const MoveRequest& request) {
  if (request.attempt > 1 && !marks_.empty()) {
    // Told the mark was not taken: over it again, thicker and darker.
    sheet_.addInk(handDrawnMarkMask(marks_.back(), sheet_, 1.0, config_.retry_width_gain));
    return;
  }
  if (uniform(rng_, 0, 1) < config_.sheet_move_probability) moveSheet();
  drawMark(chooser_->choose(request.board, request.mark), request.mark);
}

}  // namespace baxter
