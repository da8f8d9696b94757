#include "session/calibration_run.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "control/controller_factory.h"

namespace baxter {

std::vector<Eigen::Vector2d> calibrationMarkPlaces(const RigCalibrationConfig& config,
                                                   const Eigen::Vector2d& centre) {
  const double x = config.marks_spacing[0] / 2, y = config.marks_spacing[1] / 2;
  return {centre + Eigen::Vector2d(-x, -y), centre + Eigen::Vector2d(x, -y), centre + Eigen::Vector2d(x, y),
          centre + Eigen::Vector2d(-x, y), centre};
}

std::vector<Eigen::Vector2d> calibrationMarkPlacesAround(const RigCalibrationConfig& config,
                                                         const std::vector<Stroke>& drawing,
                                                         const SheetConfig& sheet) {
  Eigen::Vector2d low = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d high = -low;
  for (const Stroke& stroke : drawing) {
    for (const Eigen::Vector2d& p : stroke.points) {
      low = low.cwiseMin(p);
      high = high.cwiseMax(p);
    }
  }
  if (!low.allFinite()) return {};
  const double m = config.marks_margin;
  const double x = std::max(0.0, sheet.dot_spacing_x / 2 - 0.016),
               y = std::max(0.0, sheet.dot_spacing_y / 2 - 0.016);
  std::vector<Eigen::Vector2d> places = {{low.x() - m, low.y() - m},
                                         {high.x() + m, low.y() - m},
                                         {high.x() + m, high.y() + m},
                                         {low.x() - m, high.y() + m}};
  for (Eigen::Vector2d& p : places) p = Eigen::Vector2d(std::clamp(p.x(), -x, x), std::clamp(p.y(), -y, y));
  return places;
}

std::vector<Stroke> calibrationMarkStrokes(const RigCalibrationConfig& config,
                                           const std::vector<Eigen::Vector2d>& places) {
  std::vector<Stroke> strokes;
  const double r = config.mark_diameter / 2;
  const int n = 48;
  for (const Eigen::Vector2d& c : places) {
    Stroke& s = strokes.emplace_back();
    for (int i = 0; i <= n; ++i) {
      const double a = 2 * M_PI * (i % n) / n;
      s.points.push_back(c + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
    }
  }
  return strokes;
}

namespace {

// The circle through points in the least-squares sense of Kåsa (the
// algebraic fit: x² + y² + D x + E y + F = 0), centre and radius; false
// when the points do not determine one.
bool fitCircle(const std::vector<Eigen::Vector2d>& points, Eigen::Vector2d& centre, double& radius) {
  if (points.size() < 3) return false;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const Eigen::Vector2d& q : points) {
    const Eigen::Vector2d p = q - mean;
    const Eigen::Vector3d row(p.x(), p.y(), 1.0);
    A += row * row.transpose();
    b -= row * p.squaredNorm();
  }
  const Eigen::Vector3d x = A.ldlt().solve(b);
  if (!x.allFinite()) return false;
  centre = mean + Eigen::Vector2d(-x[0] / 2, -x[1] / 2);
  const double r2 = (x[0] * x[0] + x[1] * x[1]) / 4 - x[2];
  if (!(r2 > 0)) return false;
  radius = std::sqrt(r2);
  return true;
}

}  // namespace

std::vector<CalibrationMark> findCalibrationMarks(const cv::Mat& ink, const FrontView& view,
                                                  const std::vector<Eigen::Vector2d>& places,
                                                  const RigCalibrationConfig& config) {
  std::vector<CalibrationMark> marks;
  const double px_per_m = view.px_per_mm * 1000.0;
  const int reach = static_cast<int>(std::ceil((config.mark_search + config.mark_diameter / 2) * px_per_m));
  const cv::Rect whole(cv::Point(0, 0), ink.size());
  for (const Eigen::Vector2d& place : places) {
    CalibrationMark& mark = marks.emplace_back();
    mark.planned = place;
    if (ink.empty()) continue;
    const cv::Point2d at = view.pixel(place);
    const cv::Rect window =
        cv::Rect(static_cast<int>(std::lround(at.x)) - reach, static_cast<int>(std::lround(at.y)) - reach,
                 2 * reach + 1, 2 * reach + 1) &
        whole;
    if (window.area() == 0) continue;
    cv::Mat labels, stats, centroids;
    const int count = cv::connectedComponentsWithStats(ink(window), labels, stats, centroids, 8, CV_32S);
    // The pieces of ink by size, the largest first: the first that is a
    // circle of about the mark's size is the mark (a line through the
    // window, a blot or a speck is not).
    std::vector<int> pieces;
    for (int i = 1; i < count; ++i) pieces.push_back(i);
    std::sort(pieces.begin(), pieces.end(), [&](int a, int b) {
      return stats.at<int>(a, cv::CC_STAT_AREA) > stats.at<int>(b, cv::CC_STAT_AREA);
    });
    const double wanted = config.mark_diameter / 2;
    bool found = false;
    Eigen::Vector2d centre;
    double radius = 0.0;
    for (const int piece : pieces) {
      std::vector<Eigen::Vector2d> points;
      for (int y = 0; y < labels.rows; ++y) {
        const int* row = labels.ptr<int>(y);
        for (int x = 0; x < labels.cols; ++x) {
          if (row[x] != piece) continue;
          // The pixel's centre in the sheet frame (FrontView::pixel, inverted).
          points.emplace_back((x + window.x) / px_per_m - view.zone_width / 2,
                              (y + window.y) / px_per_m - view.zone_height / 2);
        }
      }
      if (!fitCircle(points, centre, radius) || std::abs(radius - wanted) > wanted / 2 ||
          (centre - place).norm() > config.mark_search)
        continue;
      // Ink all round the circle, within a third of its radius of it.
      double spread = 0.0;
      for (const Eigen::Vector2d& p : points) spread += std::abs((p - centre).norm() - radius);
      if (spread / points.size() > radius / 3) continue;
      found = true;
      break;
    }
    if (!found) continue;
    mark.found = true;
    mark.seen = centre;
    mark.radius = radius;
  }
  return marks;
}

MarkFit fitCalibrationMarks(const std::vector<CalibrationMark>& marks) {
  MarkFit fit;
  Eigen::Vector2d planned_mean = Eigen::Vector2d::Zero(), seen_mean = Eigen::Vector2d::Zero();
  for (const CalibrationMark& m : marks) {
    if (!m.found) continue;
    ++fit.marks;
    planned_mean += m.planned;
    seen_mean += m.seen;
  }
  if (fit.marks == 0) return fit;
  planned_mean /= fit.marks;
  seen_mean /= fit.marks;
  fit.offset = seen_mean - planned_mean;
  double dot = 0.0, cross = 0.0;
  for (const CalibrationMark& m : marks) {
    if (!m.found) continue;
    const Eigen::Vector2d p = m.planned - planned_mean, s = m.seen - seen_mean;
    dot += p.dot(s);
    cross += p.x() * s.y() - p.y() * s.x();
    fit.residual = std::max(fit.residual, (m.seen - m.planned - fit.offset).norm());
  }
  fit.turn = fit.marks >= 2 ? std::atan2(cross, dot) : 0.0;
  return fit;
}

RigCalibrationRun calibrateRig(const RigCalibrationSetup& setup) {
  if (!setup.robot || !setup.model)
    throw std::logic_error("calibrateRig: the robot and its model are needed");
  RobotBackend& robot = *setup.robot;
  const RigCalibrationConfig& config = setup.config;
  RigCalibrationRun run;
  const double start = robot.time();
  run.before = modelCalibration(*setup.model);
  run.calibration = run.before;
  auto finish = [&](const std::string& failure) {
    run.failure = failure;
    run.calibrated = failure.empty();
    run.time_s = robot.time() - start;
    return std::move(run);
  };

  // 1. The camera's mount from the sheet seen from several poses.
  SessionConfig looks = setup.session;
  looks.completion.passes = 0;
  looks.sheet_tracking.between_strokes = false;
  {
    DrawingSession session(robot, *setup.model, looks, setup.truth);
    const std::string hand =
        setup.model->joint(setup.model->link("left_hand_camera").parent_joint).parent_link;
    run.views = session.handEyeViews(setup.model->armChain("base", hand), config, setup.progress);
  }
  std::vector<Eigen::Isometry3d> cMo, rMe;
  for (const HandEyeView& view : run.views) {
    if (!view.found) continue;
    cMo.push_back(view.seen.cMo);
    rMe.push_back(view.rMe);
  }
  if (std::none_of(run.views.begin(), run.views.end(), [](const HandEyeView& v) { return v.found; }))
    return finish("the hand camera did not find the sheet's four dots from the initial pose" +
                  std::string(run.views.size() > 1 ? " nor from any place of the sheet search" : "") +
                  (run.views.empty() ? std::string() : ": " + run.views.front().outcome));
  run.hand_eye = solveEyeInHand(cMo, rMe);
  if (!run.hand_eye.solved || run.hand_eye.widest_turn_deg < 2.0)
    return finish("the " + std::to_string(cMo.size()) + " views that showed the sheet (of " +
                  std::to_string(run.views.size()) +
                  ") do not determine the camera's mount: too few, or not turned enough about two axes");
  run.calibration.setHandCamera(run.hand_eye.eMc);
  run.calibration.views = static_cast<int>(cMo.size());
  run.calibration.sheet_spread_mm = run.hand_eye.sheet_spread_mm;
  run.calibration.sheet_spread_deg = run.hand_eye.sheet_spread_deg;
  run.calibration.widest_turn_deg = run.hand_eye.widest_turn_deg;

  // 2. The marks, drawn with the camera so mounted, the pen's tip as the
  // model (or the calibration before) has it.
  const RobotModel mounted = calibratedModel(*setup.model, run.calibration);
  StrokeTimingConfig timing = setup.timing;
  timing.max_drawing_speed = config.max_speed;
  const std::vector<Stroke> strokes = calibrationMarkStrokes(config, setup.mark_places);
  const PenTrajectory trajectory = timeStrokes(strokes, timing);
  const ArmChain pen_chain = mounted.armChain("base", "right_pen_tip");
  std::unique_ptr<DrawingController> controller = makeController(setup.controller, pen_chain);
  DrawingSession session(robot, mounted, looks, setup.truth);
  run.marks_session = session.run(trajectory, *controller, setup.progress);
  const SessionResult& marks = run.marks_session;
  if (!marks.completed || marks.drawn.ink.empty()) {
    return finish("the marks were not drawn and seen: " +
                  (marks.stop_reason.empty() ? std::string("no picture of them") : marks.stop_reason));
  }
  run.marks = findCalibrationMarks(marks.drawn.ink, marks.view, setup.mark_places, config);
  run.mark_fit = fitCalibrationMarks(run.marks);
  run.calibration.marks = run.mark_fit.marks;
  run.calibration.marks_residual_mm = run.mark_fit.residual * 1000.0;
  run.calibration.marks_turn_deg = run.mark_fit.turn * 180.0 / M_PI;
  if (run.mark_fit.marks < 3)
    return finish("the camera found " + std::to_string(run.mark_fit.marks) + " of the " +
                  std::to_string(run.marks.size()) + " marks (at least 3 are needed) within " +
                  std::to_string(static_cast<int>(std::lround(config.mark_search * 1000))) +
                  " mm of their places");
  // The offset in the pen's frame: each mark's as the pen was held while
  // drawing it (the gripper turns about the pen from place to place, and
  // an offset across the pen turns with it), their mean.
  const Eigen::Matrix3d sheet = marks.sheet.rMo.linear();
  std::vector<Eigen::Matrix3d> pen_of_mark(run.marks.size(), Eigen::Matrix3d::Zero());
  std::vector<bool> have_pen(run.marks.size(), false);
  for (const SessionTick& tick : marks.log) {
    if (!tick.drawing || tick.stroke < 0 || tick.stroke >= static_cast<int>(run.marks.size()) ||
        have_pen[tick.stroke])
      continue;
    pen_of_mark[tick.stroke] = pen_chain.tipPose(tick.q).linear();
    have_pen[tick.stroke] = true;
  }
  Eigen::Vector3d in_pen = Eigen::Vector3d::Zero();
  int used = 0;
  for (size_t i = 0; i < run.marks.size(); ++i) {
    const CalibrationMark& mark = run.marks[i];
    if (!mark.found || !have_pen[i]) continue;
    const Eigen::Vector2d d = mark.seen - mark.planned;
    in_pen += pen_of_mark[i].transpose() * (sheet * Eigen::Vector3d(d.x(), d.y(), 0));
    ++used;
  }
  if (used < 3) return finish("the marks' log does not show the pen drawing at least 3 of the marks found");
  in_pen /= used;
  in_pen.z() = 0.0;  // the pen's length: for the touch and the force
  // What the offset leaves of each mark.
  double residual = 0.0;
  for (size_t i = 0; i < run.marks.size(); ++i) {
    const CalibrationMark& mark = run.marks[i];
    if (!mark.found || !have_pen[i]) continue;
    const Eigen::Vector3d moved = sheet.transpose() * pen_of_mark[i] * in_pen;
    residual = std::max(residual, (mark.seen - mark.planned - moved.head<2>()).norm());
  }
  run.calibration.marks_residual_mm = residual * 1000.0;
  run.calibration.pen_tip_offset_mm += in_pen * 1000.0;
  return finish("");
}

}  // namespace baxter
