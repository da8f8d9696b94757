#include "session/drawing_session.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "control/controller_factory.h"
#include "control/joint_move.h"
#include "evaluation/input_reference_image.h"
#include "io/interrupt.h"
#include "planning/stroke_timing.h"
#include "vision/haptic_sheet.h"
#include "vision/pose_solver.h"
#include "vision/sheet_pose.h"

namespace baxter {

namespace {

// m: the drawing's touch points must span at least this each way for a
// plane (or, along one way only, for a line).
constexpr double kTouchSpreadMin = 0.02;

// A sample held until a condition has been met for a dwell time, for at
// most a timeout, measured in robot time.
struct DwellHold {
  double since = -1.0;      // when the sample was first held
  double met_since = -1.0;  // when the condition last became true

  // True while the sample is to be held; a release by the timeout counts
  // one in timeouts. A release makes the next call start afresh.
  bool holds(double now, bool met, double dwell, double timeout, int& timeouts) {
    if (since < 0) since = now;
    if (!met) {
      met_since = -1.0;
    } else if (met_since < 0) {
      met_since = now;
    }
    const bool done = met && now - met_since >= dwell;
    const bool timed_out = now - since >= timeout;
    if (!done && !timed_out) return true;
    if (!done) ++timeouts;
    since = met_since = -1.0;
    return false;
  }
};

// The pen tip target of a sample, with the pen perpendicular to the sheet.
PoseTarget penPose(const PenSample& sample, const Eigen::Isometry3d& rMo) {
  PoseTarget target;
  target.pose = rMo;
  target.pose.translation() = rMo * sample.position;
  target.free_rotation_about_z = true;
  return target;
}

// The dots of a picture, searched with the expected size of the estimate's
// pictures first, then at other sizes (a closer or farther camera).
bool findDotsAtAnySize(const cv::Mat& image, const DotTrackerConfig& config,
                       std::array<Eigen::Vector2d, 4>& dots) {
  const double nominal = config.expected_diameter_px;
  for (const double scale : {1.0, 1.5, 2.2, 3.2, 0.7}) {
    DotTrackerConfig sized = config;
    sized.expected_diameter_px = nominal * scale;
    DotTracker tracker(sized);
    if (tracker.process(image) == 4) {
      dots = tracker.dots();
      return true;
    }
  }
  return false;
}

// mm of paper per pixel at the dots: their spacing over their distance in
// the picture, averaged over the four sides (clockwise from the upper-left).
double paperPerPixelMm(const std::array<Eigen::Vector2d, 4>& dots, const SheetConfig& sheet) {
  const double x = 1000 * sheet.dot_spacing_x, y = 1000 * sheet.dot_spacing_y;
  const double sum = x / (dots[1] - dots[0]).norm() + y / (dots[2] - dots[1]).norm() +
                     x / (dots[2] - dots[3]).norm() + y / (dots[3] - dots[0]).norm();
  return sum / 4;
}

// Three points of the drawing's strokes (sheet frame, on the paper) spread as
// far apart as they go: the one farthest from their centre, the one farthest
// from it, and the one farthest from the line through both. False when the
// first two are closer than kTouchSpreadMin (a drawing too small to touch
// for a plane); `straight` when the third is closer than that to their line
// (a drawing nearly straight, whose three points give no tilt across it).
bool spreadDrawingPoints(const PenTrajectory& trajectory, std::array<Eigen::Vector3d, 3>& points,
                         bool& straight) {
  std::vector<Eigen::Vector2d> drawn;
  for (const PenSample& sample : trajectory.samples)
    if (sample.drawing) drawn.push_back(sample.position.head<2>());
  if (drawn.size() < 3) return false;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : drawn) centre += p;
  centre /= static_cast<double>(drawn.size());
  auto farthest = [&](auto distance) {
    return *std::max_element(
        drawn.begin(), drawn.end(),
        [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return distance(a) < distance(b); });
  };
  const Eigen::Vector2d a = farthest([&](const Eigen::Vector2d& p) { return (p - centre).norm(); });
  const Eigen::Vector2d b = farthest([&](const Eigen::Vector2d& p) { return (p - a).norm(); });
  if ((b - a).norm() < kTouchSpreadMin) return false;
  const Eigen::Vector2d along = (b - a).normalized();
  auto off_line = [&](const Eigen::Vector2d& p) {
    const Eigen::Vector2d d = p - a;
    return std::abs(along.x() * d.y() - along.y() * d.x());
  };
  const Eigen::Vector2d c = farthest(off_line);
  straight = off_line(c) < kTouchSpreadMin;
  points = {Eigen::Vector3d(a.x(), a.y(), 0), Eigen::Vector3d(b.x(), b.y(), 0),
            Eigen::Vector3d(c.x(), c.y(), 0)};
  return true;
}

// The plane through the line of two touched points, turned about that line
// as the estimate's (a drawing nearly straight: its touches give no tilt
// across it, and none is needed beyond its width).
Eigen::Isometry3d planeAlongLine(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                 const Eigen::Isometry3d& estimate) {
  const Eigen::Vector3d along = (b - a).normalized();
  const Eigen::Vector3d normal = estimate.linear().col(2);
  Eigen::Isometry3d plane = Eigen::Isometry3d::Identity();
  plane.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(),
                                                      (normal - normal.dot(along) * along).normalized())
                       .toRotationMatrix();
  plane.translation() = (a + b) / 2;
  return plane;
}

// The backend stopped the robot: the session ends where it is.
struct RobotFault : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The pen found no paper under a point it was to touch.
struct SheetNotTouched : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Ctrl-C or SIGTERM: the session ends where it is, as on a fault.
struct Interrupted : std::runtime_error {
  explicit Interrupted(int signal_number)
      : std::runtime_error(interruptName(signal_number)), signal(signal_number) {}
  int signal;
};

// The paper's surface along the sheet's z (into the paper) where the pen
// touched it while drawing: the median height of the pen tip in contact,
// less its indentation; NaN with fewer than 100 ticks in contact.
double paperSurfaceFromLog(const std::vector<SessionTick>& log, const Eigen::Isometry3d& rMo,
                           double indentation) {
  const Eigen::Isometry3d oMr = rMo.inverse();
  std::vector<double> heights;
  for (const SessionTick& tick : log) {
    if (tick.drawing && tick.contact) heights.push_back((oMr * tick.pen_position).z());
  }
  if (heights.size() < 100) return std::numeric_limits<double>::quiet_NaN();
  const auto middle = heights.begin() + static_cast<long>(heights.size() / 2);
  std::nth_element(heights.begin(), middle, heights.end());
  return *middle - indentation;
}

}  // namespace

void DrawingSession::readChecked(RobotState& state) {
  robot_.read(state);
  // The backend reads first, so that over ROS its watchdog has put the arms
  // in hold before the session learns of the request.
  if (interruptRequested()) throw Interrupted(interruptSignal());
  if (state.fault) throw RobotFault(robot_.faultMessage());
}

void DrawingSession::waitChecked() {
  robot_.waitForNextTick();
  RobotState state;
  readChecked(state);
}

DrawingSession::DrawingSession(RobotBackend& robot, const RobotModel& model, SessionConfig config,
                               const SimulationTruth* truth)
    : robot_(robot),
      config_(std::move(config)),
      truth_(truth),
      pen_chain_(model.armChain("base", "right_pen_tip")),
      camera_chain_(model.armChain("base", "left_hand_camera")),
      track_dots_(config_.sheet_estimation.dots) {}

void DrawingSession::hold(double seconds) {
  RobotState state;
  readChecked(state);
  const JointVector right = state.right.position;
  const int ticks = static_cast<int>(seconds / robot_.controlPeriod());
  for (int t = 0; t < ticks; ++t) {
    robot_.write(ArmSide::kLeft, {CommandMode::kPosition, config_.initial_pose.left});
    robot_.write(ArmSide::kRight, {CommandMode::kPosition, right});
    waitChecked();
  }
}

void DrawingSession::moveRightArmTo(const JointVector& target,
                                    const std::function<void(const SessionProgress&)>& progress,
                                    const std::string& phase) {
  JointMove move;
  move.seconds = 1.0;
  move.joint_speed = config_.move_joint_speed;
  move.other_hold = config_.initial_pose.left;
  move.each_tick = [&](int t, int ticks) {
    RobotState now;
    readChecked(now);
    if (progress && t % 250 == 0) progress({phase, static_cast<double>(t) / ticks, robot_.time()});
  };
  moveRightArm(robot_, target, move);
  hold(config_.settle_time);
}

void DrawingSession::moveLeftArmTo(const JointVector& target) {
  RobotState state;
  readChecked(state);
  JointMove move;
  move.seconds = 1.0;
  move.joint_speed = config_.move_joint_speed;
  move.other_hold = state.right.position;
  move.hold_ticks = static_cast<int>(config_.settle_time / robot_.controlPeriod());
  move.each_tick = [&](int, int) {
    RobotState now;
    readChecked(now);
  };
  moveArm(robot_, ArmSide::kLeft, target, move);
}

int DrawingSession::lookFromSearchPlaces(
    const JointVector& from, const std::function<bool(const Eigen::Isometry3d& move, bool reached)>& look) {
  const Eigen::Isometry3d rMc = camera_chain_.tipPose(from);
  const std::vector<Eigen::Isometry3d> moves = sheetSearchMoves(config_.sheet_search);
  for (size_t i = 0; i < moves.size(); ++i) {
    PoseTarget camera;
    camera.pose = rMc * moves[i];
    const PoseSolution there = solvePose(camera_chain_, camera, from);
    if (there.converged) moveLeftArmTo(there.q);
    if (look(moves[i], there.converged)) return static_cast<int>(i);
  }
  return -1;
}

SheetEstimate DrawingSession::findSheet(SessionResult& result,
                                        const std::function<void(const SessionProgress&)>& progress) {
  const size_t places = sheetSearchMoves(config_.sheet_search).size();
  SheetSearchPlace initial;
  try {
    return estimateSheetPose(robot_, camera_chain_, config_.sheet, config_.sheet_estimation);
  } catch (const SheetNotFound& not_found) {
    if (places == 0) throw;
    initial.outcome = not_found.what();
    initial.seen = not_found.seen;
  }
  result.sheet_search.push_back(std::move(initial));
  RobotState state;
  readChecked(state);
  SheetEstimationConfig at_place = config_.sheet_estimation;
  at_place.max_frames = std::max(config_.sheet_search.pictures_per_place, at_place.frames_to_refine);
  SheetEstimate found;
  const int at = lookFromSearchPlaces(state.left.position, [&](const Eigen::Isometry3d& move, bool reached) {
    if (progress)
      progress({"sheet search", static_cast<double>(result.sheet_search.size() - 1) / places, robot_.time()});
    SheetSearchPlace& place = result.sheet_search.emplace_back();
    place.move = move;
    place.reached = reached;
    if (!reached) {
      place.outcome = "out of the left arm's reach";
      return false;
    }
    try {
      found = estimateSheetPose(robot_, camera_chain_, config_.sheet, at_place);
      place.found = true;
      place.outcome = "the four dots found";
      place.seen = found;
      return true;
    } catch (const SheetNotFound& not_found) {
      place.outcome = not_found.what();
      place.seen = not_found.seen;
      return false;
    }
  });
  // rMo is in the robot's frame: the arm's way back changes nothing.
  moveLeftArmTo(config_.initial_pose.left);
  if (at >= 0) return found;
  const auto looked_from =
      static_cast<size_t>(std::count_if(result.sheet_search.begin() + 1, result.sheet_search.end(),
                                        [](const SheetSearchPlace& place) { return place.reached; }));
  const SheetSearchPlace& first = result.sheet_search.front();
  throw SheetNotFound(first.outcome + "; nor from " + std::to_string(looked_from) +
                          " other places of the search (" + std::to_string(places - looked_from) +
                          " out of the left arm's reach)",
                      first.seen);
}

std::vector<HandEyeView> DrawingSession::handEyeViews(
    const ArmChain& hand_chain, const RigCalibrationConfig& calibration,
    const std::function<void(const SessionProgress&)>& progress) {
  moveRightArmTo(config_.initial_pose.right, progress, "initial pose");
  moveLeftArmTo(config_.initial_pose.left);
  std::vector<HandEyeView> views;
  auto look = [&](const Eigen::Isometry3d& move, bool reached) {
    HandEyeView& view = views.emplace_back();
    view.move = move;
    view.reached = reached;
    if (!reached) {
      view.outcome = "out of the left arm's reach";
      return;
    }
    try {
      view.seen = estimateSheetPose(robot_, camera_chain_, config_.sheet, config_.sheet_estimation);
      RobotState state;
      readChecked(state);
      view.found = true;
      view.rMe = hand_chain.tipPose(state.left.position);
    } catch (const SheetNotFound& not_found) {
      view.outcome = not_found.what();
      view.seen = not_found.seen;
    }
  };
  if (progress) progress({"calibration views", 0.0, robot_.time()});
  look(Eigen::Isometry3d::Identity(), true);
  JointVector from = config_.initial_pose.left;
  if (!views.front().found && !sheetSearchMoves(config_.sheet_search).empty()) {
    // The four dots not all seen from the initial pose: the sheet search's
    // places, and the views turned about the first that shows them.
    RobotState state;
    readChecked(state);
    SheetEstimationConfig at_place = config_.sheet_estimation;
    at_place.max_frames = std::max(config_.sheet_search.pictures_per_place, at_place.frames_to_refine);
    lookFromSearchPlaces(state.left.position, [&](const Eigen::Isometry3d& move, bool reached) {
      if (!reached) return false;
      try {
        HandEyeView view;
        view.move = move;
        view.reached = true;
        view.seen = estimateSheetPose(robot_, camera_chain_, config_.sheet, at_place);
        RobotState here;
        readChecked(here);
        view.found = true;
        view.rMe = hand_chain.tipPose(here.left.position);
        view.outcome = "the four dots seen from a place of the sheet search";
        views.push_back(view);
        from = here.left.position;
        return true;
      } catch (const SheetNotFound&) {
        return false;
      }
    });
  }
  if (!views.back().found) {
    moveLeftArmTo(config_.initial_pose.left);
    return views;
  }
  const Eigen::Vector3d centre = views.back().seen.cMo.translation();  // the sheet's, from there
  const Eigen::Isometry3d rMc = camera_chain_.tipPose(from);
  const std::vector<Eigen::Isometry3d> moves = handEyeMoves(calibration, centre);
  for (size_t i = 0; i < moves.size(); ++i) {
    if (progress)
      progress({"calibration views", static_cast<double>(i + 1) / (moves.size() + 1), robot_.time()});
    // A turn out of the arm's reach is tried again at half the angle.
    Eigen::Isometry3d move = moves[i];
    PoseTarget camera;
    camera.pose = rMc * move;
    PoseSolution there = solvePose(camera_chain_, camera, from);
    if (!there.converged) {
      const Eigen::AngleAxisd turn(move.linear());
      move = Eigen::Translation3d(centre) * Eigen::AngleAxisd(turn.angle() / 2, turn.axis()) *
             Eigen::Translation3d(-centre);
      camera.pose = rMc * move;
      there = solvePose(camera_chain_, camera, from);
    }
    if (there.converged) moveLeftArmTo(there.q);
    look(move, there.converged);
  }
  moveLeftArmTo(config_.initial_pose.left);
  return views;
}

void DrawingSession::estimateSheet(SessionResult& result,
                                   const std::function<void(const SessionProgress&)>& progress) {
  const SheetEstimateChoice& choice = config_.sheet_estimate;
  result.sheet_method = sheetEstimateMethodName(choice.method);
  if (choice.method == SheetEstimateMethod::kGiven) {
    result.sheet = SheetEstimate{};
    result.sheet.rMo = choice.givenPose();
    // The scene before the drawing, for the report; it estimates nothing.
    robot_.grabLeftHandImage(result.camera_before);
  } else {
    result.sheet = findSheet(result, progress);
    result.camera_before = result.sheet.last_frame;
    if (result.sheet_search.empty()) {
      // Seen from the initial pose, as the sheet's tracking sees it: a sheet
      // moved after this (while it is touched, say) is a move to follow.
      have_track_reference_ = true;
      track_reference_ = result.sheet.rMo;
    }
  }
  result.sheet.rMo = choice.believed(result.sheet.rMo);
  result.sheet_before_touch = result.sheet.rMo;
}

void DrawingSession::touchSheet(SessionResult& result, const PenTrajectory& trajectory,
                                const std::function<void(const SessionProgress&)>& progress) {
  const SheetEstimateChoice& choice = config_.sheet_estimate;
  if (!touchesTheSheet(choice.method)) return;

  // The thesis's three touches: the upper-left, upper-right and lower-left
  // dots where the estimate puts them, or three points of the drawing, the
  // pen coming down along the estimate's normal.
  const Eigen::Isometry3d believed = result.sheet.rMo;
  const std::array<Eigen::Vector3d, 4> dots = config_.sheet.dotCenters();
  std::array<Eigen::Vector3d, 3> on_sheet = {dots[0], dots[1], dots[3]};
  std::array<std::string, 3> names = {"upper-left dot", "upper-right dot", "lower-left dot"};
  result.touch_points = "dots";
  bool straight = false;
  if (choice.method == SheetEstimateMethod::kVisualThenTouch &&
      choice.touch_points == TouchPoints::kDrawing && spreadDrawingPoints(trajectory, on_sheet, straight)) {
    names = {"drawing's first touch point", "drawing's second touch point", "drawing's third touch point"};
    result.touch_points = "drawing";
  }
  const std::array<Eigen::Vector3d, 3> points = {believed * on_sheet[0], believed * on_sheet[1],
                                                 believed * on_sheet[2]};
  const std::unique_ptr<DrawingController> controller = makeController(config_.touch_controller, pen_chain_);
  const double start = robot_.time();
  RobotState state;
  readChecked(state);
  TouchResult touch;
  int last_dot = -1;
  try {
    touch = touchThreePoints(
        robot_, *controller, pen_chain_, points, believed, config_.initial_pose.left, choice.touch,
        [&](int dot) {
          RobotState now;
          readChecked(now);
          if (progress && dot != last_dot) progress({"sheet touch", dot / 3.0, robot_.time()});
          last_dot = dot;
        },
        &names);
  } catch (const RobotFault&) {
    throw;
  } catch (const Interrupted&) {
    throw;
  } catch (const std::runtime_error& e) {
    result.touch_time_s = robot_.time() - start;
    controller->stop(robot_);
    penUpAndStop(believed);
    moveRightArmTo(config_.initial_pose.right, progress, "back to the initial pose");
    throw SheetNotTouched(std::string("the sheet could not be touched: ") + e.what());
  }
  controller->stop(robot_);
  result.touch_time_s = robot_.time() - start;
  result.touched = true;
  result.touch_contacts = touch.contacts;
  result.touch_forces = touch.forces;
  if (choice.method == SheetEstimateMethod::kTouch) {
    result.sheet.rMo = touch.rMo;
  } else {
    const std::array<Eigen::Vector3d, 3>& c = touch.contacts;
    result.sheet.rMo =
        refineWithTouchedPlane(believed, straight ? planeAlongLine(c[0], c[1], believed)
                                                  : planeThroughPoints(c, believed.linear().col(2)));
  }
}

bool DrawingSession::takeFinalPicture(const Eigen::Isometry3d& rMo, SessionResult& result,
                                      const std::function<void(const SessionProgress&)>& progress) {
  const FinalPictureConfig& wanted = config_.final_picture;
  result.final_picture_pose = "initial";
  if (wanted.camera_height > 0) {
    // Straight over the sheet's centre, image x along sheet x (the dots keep
    // their order), as close as the picture's resolution asks.
    PoseTarget camera;
    camera.pose = rMo;
    camera.pose.translation() = rMo * Eigen::Vector3d(0, 0, -wanted.camera_height);
    const JointVector seed =
        config_.final_picture_seed.isZero() ? config_.initial_pose.left : config_.final_picture_seed;
    const PoseSolution close = solvePose(camera_chain_, camera, seed);
    std::ostringstream note;
    note.precision(0);
    note << std::fixed;
    if (!close.converged) {
      note << "the camera " << wanted.camera_height * 1000
           << " mm over the sheet is out of the left arm's reach (" << close.position_error * 1000
           << " mm short): the final picture is taken from the initial pose";
    } else {
      if (progress) progress({"final picture", 0.0, robot_.time()});
      moveLeftArmTo(close.q);
      const CameraIntrinsics drawing_window = result.camera_before.intrinsics;
      bool got = false;
      try {
        robot_.setLeftHandCameraResolution(wanted.width(), wanted.height());
        got = robot_.grabLeftHandImage(result.camera_after);
        // A close picture without the four dots (a part of the hand in the
        // view, say) judges nothing: the search's moves from the close pose.
        std::array<Eigen::Vector2d, 4> dots;
        if (got && !findDotsAtAnySize(result.camera_after.image, config_.sheet_estimation.dots, dots)) {
          const int at = lookFromSearchPlaces(close.q, [&](const Eigen::Isometry3d&, bool reached) {
            CameraFrame picture;
            if (!reached || !robot_.grabLeftHandImage(picture) ||
                !findDotsAtAnySize(picture.image, config_.sheet_estimation.dots, dots))
              return false;
            result.camera_after = picture;
            return true;
          });
          result.final_picture_search_place = at + 1;
        }
        robot_.setLeftHandCameraResolution(drawing_window.width, drawing_window.height);
      } catch (const RobotFault&) {
        throw;
      } catch (const Interrupted&) {
        throw;
      } catch (const std::runtime_error& e) {
        note << "the hand camera could not take the close picture (" << e.what()
             << "): the final picture is taken from the initial pose";
        got = false;
        try {
          robot_.setLeftHandCameraResolution(drawing_window.width, drawing_window.height);
        } catch (const std::runtime_error&) {
          // The picture from the initial pose then says what the camera gives.
        }
      }
      moveLeftArmTo(config_.initial_pose.left);
      if (got) {
        result.final_picture_pose = "close";
        return true;
      }
      if (note.str().empty())
        note << "the hand camera gave no close picture: it is taken from the initial pose";
    }
    result.final_picture_note = note.str();
  }
  return robot_.grabLeftHandImage(result.camera_after);
}

std::string DrawingSession::checkReach(const PenTrajectory& trajectory, const Eigen::Isometry3d& rMo) const {
  JointVector q = config_.initial_pose.right;
  for (size_t i = 0; i < trajectory.samples.size(); i += 5) {
    const PenSample& sample = trajectory.samples[i];
    PoseTarget target = penPose(sample, rMo);
    target.position_tolerance = config_.reach_tolerance / 10;
    const PoseSolution solution = solvePose(pen_chain_, target, q);
    if (!solution.converged && solution.position_error > config_.reach_tolerance) {
      std::ostringstream message;
      message.precision(0);
      message << std::fixed;
      message << "the drawing is out of the right arm's reach";
      if (sample.stroke >= 0) message << " at stroke " << sample.stroke + 1;
      message << " (sheet point x " << sample.position.x() * 1000 << " mm, y " << sample.position.y() * 1000
              << " mm, " << -sample.position.z() * 1000 << " mm above the paper; the pen tip stays "
              << solution.position_error * 1000 << " mm short)";
      return message.str();
    }
    q = solution.q;
  }
  return {};
}

void DrawingSession::penUpAndStop(const Eigen::Isometry3d& rMo) {
  RobotState state;
  readChecked(state);
  PoseTarget up;
  up.pose = rMo;
  up.pose.translation() = pen_chain_.tipPose(state.right.position).translation() - 0.05 * rMo.linear().col(2);
  up.free_rotation_about_z = true;
  const PoseSolution solution = solvePose(pen_chain_, up, state.right.position);
  moveRightArmTo(solution.converged ? solution.q : state.right.position, {}, "safe stop");
}

bool DrawingSession::trackSheet(SessionResult& result, Eigen::Isometry3d& rMo, const RobotState& state) {
  ++result.sheet_track_pictures;
  CameraFrame picture;
  if (!robot_.grabLeftHandImage(picture) || track_dots_.process(picture.image) < 4) {
    ++result.sheet_track_misses;  // the dots hidden (the arm, the hand): the sheet as it was
    return false;
  }
  SheetPoseEstimator estimator(config_.sheet.dotCenters());
  const SheetPoseEstimate pose = estimator.estimate(track_dots_.dots(), picture.intrinsics);
  if (!pose.valid || pose.residual_px > config_.sheet_estimation.max_residual_px) {
    ++result.sheet_track_misses;
    track_dots_.reset();
    return false;
  }
  const Eigen::Isometry3d seen = camera_chain_.tipPose(state.left.position) * pose.cMo;
  if (!have_track_reference_) {  // the sheet where the drawing began (not seen from here before)
    have_track_reference_ = true;
    track_reference_ = seen;
    return false;
  }
  // The move since, in the sheet's plane (the camera's estimate of the
  // plane itself is not the touched one's), and what of it is new.
  const Eigen::Isometry3d moved = track_reference_.inverse() * seen;
  const Eigen::Vector2d shift = moved.translation().head<2>();
  const double rotation = std::atan2(moved.linear()(1, 0), moved.linear()(0, 0));
  Eigen::Isometry3d in_plane = Eigen::Isometry3d::Identity();
  in_plane.translation() << shift, 0.0;
  in_plane.linear() = Eigen::AngleAxisd(rotation, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Isometry3d change = track_applied_.inverse() * in_plane;
  const double turned = std::abs(std::atan2(change.linear()(1, 0), change.linear()(0, 0)));
  if (change.translation().head<2>().norm() < config_.sheet_tracking.min_shift &&
      turned * 180 / M_PI < config_.sheet_tracking.min_rotation_deg)
    return false;
  SheetMoveSeen seen_move;
  seen_move.time = state.time;
  seen_move.first_tick = result.log.size();
  seen_move.shift = shift;
  seen_move.rotation = rotation;
  seen_move.before = rMo;
  rMo = rMo * change;  // the estimate as the drawing began, moved as the sheet was
  track_applied_ = in_plane;
  seen_move.rMo = rMo;
  result.sheet.rMo = rMo;
  result.sheet_moves.push_back(seen_move);
  return true;
}

bool DrawingSession::drawTrajectory(const PenTrajectory& trajectory, DrawingController& controller,
                                    const Eigen::Isometry3d& rMo, SessionResult& result,
                                    const std::function<void(const SessionProgress&)>& progress,
                                    const std::string& phase) {
  Eigen::Isometry3d drawn_on = rMo;  // the sheet as the drawing goes on (a moved sheet followed)
  const bool tracking = config_.sheet_tracking.between_strokes;
  RobotState state;
  if (tracking) {  // the right arm out of the camera's view: the sheet as it is
    moveRightArmTo(config_.initial_pose.right, progress, "sheet check");
    readChecked(state);
    trackSheet(result, drawn_on, state);
  }
  const PoseSolution first =
      solvePose(pen_chain_, penPose(trajectory.samples.front(), drawn_on), config_.initial_pose.right);
  moveRightArmTo(first.q, progress, "approach");
  readChecked(state);
  controller.start(robot_, state);
  ControlInput input;
  ControlOutput output;
  bool looked = true;  // at the sheet since the last stroke (the look above is the first stroke's)
  input.rMo = drawn_on;
  input.period = robot_.controlPeriod();
  // Room in the log for every hold to run into its timeout, up to a
  // minute of holds in all (past that a long hold may grow the log).
  size_t settle_points = 0, strokes = 0;
  for (size_t k = 0; k < trajectory.samples.size(); ++k) {
    settle_points += trajectory.samples[k].settle ? 1 : 0;
    strokes += trajectory.startsStroke(k) ? 1 : 0;
  }
  const double period = robot_.controlPeriod();
  const size_t settle_ticks = static_cast<size_t>(config_.settle_timeout / period) + 1;
  const size_t landing_ticks = static_cast<size_t>(config_.landing_timeout / period) + 1;
  result.log.reserve(
      result.log.size() + trajectory.samples.size() +
      std::min(settle_points * settle_ticks + strokes * landing_ticks, static_cast<size_t>(60.0 / period)));
  const double drawing_start = robot_.time();
  drawing_since_ = drawing_start;
  const size_t report_every = std::max<size_t>(1, trajectory.samples.size() / 50);
  bool stopped = false;
  DwellHold settle;   // a rest above the paper, until the pen has caught up with it
  DwellHold landing;  // a stroke's first point, until the pen presses
  const double landing_force =
      config_.pen_force_band.set_by_controller ? config_.pen_force_band.min : config_.contact_detection_force;
  for (size_t i = 0; i < trajectory.samples.size();) {
    const PenSample& sample = trajectory.samples[i];
    readChecked(input.state);
    // Before each stroke after the first, at rest above the paper: the right
    // arm out of the hand camera's view (the initial pose), a look at the
    // dots, and back above the stroke on the sheet where it is now.
    looked = looked && !sample.drawing;
    if (tracking && sample.settle && !looked) {
      looked = true;
      controller.stop(robot_);
      moveRightArmTo(config_.initial_pose.right, progress, "sheet check");
      readChecked(input.state);
      if (trackSheet(result, drawn_on, input.state)) input.rMo = drawn_on;
      const PoseSolution back = solvePose(pen_chain_, penPose(sample, drawn_on), config_.initial_pose.right);
      moveRightArmTo(back.q, progress, "approach");
      readChecked(input.state);
      controller.start(robot_, input.state);
    }
    input.target = toRobotFrame(sample, drawn_on);
    bool hold_sample = false;
    if (sample.settle && config_.settle_distance > 0) {
      const double distance = (input.state.endpoint.pose.translation() - input.target.position).norm();
      const bool caught_up = distance <= config_.settle_distance &&
                             input.state.endpoint.twist.head<3>().norm() <= config_.settle_speed;
      hold_sample = settle.holds(input.state.time, caught_up, config_.settle_dwell, config_.settle_timeout,
                                 result.settle_timeouts);
      if (hold_sample) result.settle_wait_s += period;
    }
    if (trajectory.startsStroke(i) && config_.landing_timeout > 0) {
      // The force estimate of the last update: at rest on the first point until it presses.
      hold_sample = landing.holds(input.state.time, output.normal_force >= landing_force,
                                  config_.landing_dwell, config_.landing_timeout, result.landing_timeouts);
      if (hold_sample) {
        input.target.velocity.setZero();
        result.landing_wait_s += period;
      }
    }
    const auto update_start = std::chrono::steady_clock::now();
    controller.update(input, output);
    const double update_us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - update_start).count();
    update_us_total_ += update_us;
    ++updates_;
    result.controller_update_us_max = std::max(result.controller_update_us_max, update_us);
    if (output.status != ControlStatus::kOk) {
      stopped = true;
      result.completed = false;
      std::ostringstream reason;
      reason << "the " << controller.name() << " controller stopped the " << phase << " at "
             << robot_.time() - drawing_start << " s: " << statusName(output.status);
      result.stop_reason = reason.str();
      break;
    }
    robot_.write(ArmSide::kRight, output.command);
    robot_.write(ArmSide::kLeft, {CommandMode::kPosition, config_.initial_pose.left});
    robot_.waitForNextTick();

    SessionTick tick;
    tick.time = input.state.time;
    tick.q = input.state.right.position;
    tick.dq = input.state.right.velocity;
    tick.effort = input.state.right.effort;
    tick.q_desired = output.desired_position;
    tick.commanded_torque = output.commanded_torque;
    tick.pen_position = input.state.endpoint.pose.translation();
    tick.pen_reference = input.target.position;
    tick.force_in_sheet = output.force_in_sheet;
    tick.normal_force = output.normal_force;
    tick.height_offset = output.height_offset;
    tick.drawing = sample.drawing;
    tick.stroke = sample.stroke;
    tick.true_force = truth_ ? truth_->truePenForce() : 0.0;
    tick.contact = truth_ ? tick.true_force > 0.0 : output.normal_force > config_.contact_detection_force;
    result.log.push_back(tick);
    if (progress && i % report_every == 0 && !hold_sample) {
      progress({phase, static_cast<double>(i) / trajectory.samples.size(), robot_.time()});
    }
    if (!hold_sample) ++i;
  }
  result.drawing_time_s += robot_.time() - drawing_start;
  drawing_since_ = kNotDrawing;
  if (updates_ > 0) result.controller_update_us_mean = update_us_total_ / static_cast<double>(updates_);
  controller.stop(robot_);
  if (stopped) penUpAndStop(drawn_on);
  return !stopped;
}

bool DrawingSession::completeDrawing(const PenTrajectory& trajectory, DrawingController& controller,
                                     const Eigen::Isometry3d& drawn_on, SessionResult& result,
                                     const std::function<void(const SessionProgress&)>& progress) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // The paper where the pen found it while drawing: the stretches are drawn
  // on it, not where a sheet believed too high or too low would have them
  // (a force-adaptive controller would lose each landing again).
  Eigen::Isometry3d rMo = drawn_on;
  const double surface = paperSurfaceFromLog(result.log, drawn_on, config_.sheet_estimate.touch.indentation);
  if (std::isfinite(surface)) {
    result.completion_paper_offset_mm = surface * 1000;
    if (std::abs(surface) >= config_.completion.min_paper_offset)
      rMo.translate(Eigen::Vector3d(0, 0, surface));
  }
  int next_stroke = 0;  // the stretches' strokes are numbered after the drawing's
  for (const PenSample& sample : trajectory.samples) next_stroke = std::max(next_stroke, sample.stroke + 1);
  for (int pass = 1; pass <= config_.completion.passes; ++pass) {
    evaluate(result, trajectory, config_, truth_);
    CompletionPass record;
    record.coverage_before = result.drawn.ink.empty() ? nan : result.expected_vs_drawn.coverage;
    record.truth_coverage_before = truth_ ? result.expected_vs_truth.coverage : nan;
    record.truth_spurious_ink_before = truth_ ? result.expected_vs_truth.spurious_ink : nan;
    record.extra_length_before_mm = result.drawn.ink.empty() ? nan : result.expected_vs_drawn.extra_length_mm;
    record.truth_extra_length_before_mm = truth_ ? result.expected_vs_truth.extra_length_mm : nan;
    if (pass == 1) result.first_pass_drawn = result.drawn;
    if (result.drawn.ink.empty()) {
      record.note = "the picture does not show the sheet's four dots: nothing to compare with the plan";
      result.completion.push_back(std::move(record));
      return true;
    }
    record.stretches =
        missingStretches(result.expected_paths, result.drawn.ink, result.view, config_.completion.stretches);
    if (record.stretches.empty()) {
      result.completion.push_back(std::move(record));
      return true;
    }
    std::vector<Stroke> strokes;
    strokes.reserve(record.stretches.size());
    for (const MissingStretch& stretch : record.stretches) strokes.push_back({stretch.path});
    PenTrajectory more = timeStrokes(strokes, config_.completion_timing);
    for (PenSample& sample : more.samples) {
      if (sample.stroke >= 0) sample.stroke += next_stroke;
    }
    next_stroke += static_cast<int>(strokes.size());
    const std::string unreachable = checkReach(more, rMo);
    if (!unreachable.empty()) {
      record.note = unreachable;
      result.completion.push_back(std::move(record));
      return true;
    }
    const double pass_start = robot_.time();
    record.drawn = true;
    record.drawn_length_mm = measureTrajectory(more).pen_down_length * 1000;
    const bool drawn =
        drawTrajectory(more, controller, rMo, result, progress, "completion pass " + std::to_string(pass));
    moveRightArmTo(config_.initial_pose.right, progress, "back to the initial pose");
    const bool pictured = takeFinalPicture(rMo, result, progress);
    record.time_s = robot_.time() - pass_start;
    result.completion.push_back(std::move(record));
    if (!pictured) return false;
    if (!drawn) return true;  // the controller's stop ends the session's drawing as it is
  }
  return true;
}

SessionResult DrawingSession::run(const PenTrajectory& trajectory, DrawingController& controller,
                                  const std::function<void(const SessionProgress&)>& progress) {
  SessionResult result;
  const double start_time = robot_.time();
  if (trajectory.samples.empty()) throw std::runtime_error("the pen trajectory is empty: nothing to draw");
  drawing_since_ = kNotDrawing;
  update_us_total_ = 0.0;
  updates_ = 0;
  // A failure leaves the robot holding still and keeps what was taken, with
  // the expected picture beside it.
  auto failed = [&](SessionFailure failure, const std::string& reason) {
    result.completed = false;
    result.failure = failure;
    result.stop_reason = reason;
    result.session_time_s = robot_.time() - start_time;
    evaluate(result, trajectory, config_, truth_);
    return std::move(result);  // the session ends here
  };
  try {
    // 1. The initial pose.
    moveRightArmTo(config_.initial_pose.right, progress, "initial pose");
    // 2-3. The sheet from the hand camera (or as given).
    if (progress) progress({"sheet estimation", 0.0, robot_.time()});
    try {
      estimateSheet(result, progress);
    } catch (const SheetNotFound& not_found) {
      result.sheet = not_found.seen;
      result.camera_before = result.sheet.last_frame;
      RobotState state;
      readChecked(state);  // a stopped robot explains a missing picture best
      return failed(SessionFailure::kSheetNotFound, not_found.what());
    } catch (const std::runtime_error&) {
      RobotState state;
      readChecked(state);
      throw;
    }
    // 4. Every point within reach, before any motion (and again with the
    // touched sheet).
    std::string unreachable = checkReach(trajectory, result.sheet.rMo);
    if (!unreachable.empty()) return failed(SessionFailure::kOutOfReach, unreachable);
    try {
      touchSheet(result, trajectory, progress);
    } catch (const SheetNotTouched& not_touched) {
      return failed(SessionFailure::kSheetNotTouched, not_touched.what());
    }
    const Eigen::Isometry3d rMo = result.sheet.rMo;
    if (result.touched) {
      unreachable = checkReach(trajectory, rMo);
      if (!unreachable.empty())
        return failed(SessionFailure::kOutOfReach, unreachable + " (the touched sheet)");
    }

    // 5. Above the first point, then the strokes.
    result.completed = true;
    const bool drawn = drawTrajectory(trajectory, controller, rMo, result, progress, "drawing");
    RobotState state;

    // 6. Back to the initial pose, and the picture of the drawing.
    moveRightArmTo(config_.initial_pose.right, progress, "back to the initial pose");
    if (!takeFinalPicture(result.sheet.rMo, result, progress)) {
      readChecked(state);
      return failed(SessionFailure::kNoFinalPicture,
                    "the hand camera gave no picture of the finished drawing");
    }
    // 6b. The missing stretches drawn again, as the camera sees them.
    if (drawn && config_.completion.passes > 0 &&
        !completeDrawing(trajectory, controller, result.sheet.rMo, result, progress)) {
      readChecked(state);
      return failed(SessionFailure::kNoFinalPicture,
                    "the hand camera gave no picture of the drawing after a completion pass");
    }
  } catch (const RobotFault& fault) {
    // The backend has already stopped the robot; keep what was measured.
    if (!std::isnan(drawing_since_)) result.drawing_time_s += robot_.time() - drawing_since_;
    result.completed = false;
    result.robot_fault = true;
    result.stop_reason = std::string("the robot was stopped: ") + fault.what();
    result.session_time_s = robot_.time() - start_time;
    return result;
  } catch (const Interrupted& interrupted) {
    if (!std::isnan(drawing_since_)) result.drawing_time_s += robot_.time() - drawing_since_;
    result.completed = false;
    result.interrupted_by = interrupted.signal;
    result.stop_reason = std::string("interrupted by ") + interrupted.what() + " at robot time " +
                         std::to_string(robot_.time() - start_time) + " s";
    result.session_time_s = robot_.time() - start_time;
    return result;
  }
  result.session_time_s = robot_.time() - start_time;

  // 7. Expected, planned and drawn pictures, compared.
  evaluate(result, trajectory, config_, truth_);
  if (result.drawn.ink.empty()) {
    result.completed = false;
    result.failure = SessionFailure::kNoFinalPicture;
    result.stop_reason =
        "the final picture does not show the sheet's four dots: the drawing cannot be judged by the "
        "camera";
  }
  if (progress) progress({"done", 1.0, robot_.time()});
  return result;
}

void DrawingSession::evaluate(SessionResult& result, const PenTrajectory& trajectory,
                              const SessionConfig& config, const SimulationTruth* truth) {
  // Expected (the reference), planned (the measured pen tip while drawing,
  // eq. 28) and drawn (the camera) pictures.
  const Eigen::Isometry3d oMr = result.sheet.rMo.inverse();
  result.expected_paths.clear();
  result.planned_paths.clear();
  int stroke = -2;
  for (const PenSample& sample : trajectory.samples) {
    if (!sample.drawing) {
      stroke = -2;
      continue;
    }
    if (sample.stroke != stroke) result.expected_paths.emplace_back();
    stroke = sample.stroke;
    result.expected_paths.back().push_back(sample.position.head<2>());
  }
  stroke = -2;
  // Each tick in the sheet's frame as it was then (a moved sheet followed).
  const std::vector<SheetMoveSeen>& moves = result.sheet_moves;
  Eigen::Isometry3d tick_oMr = moves.empty() ? oMr : moves.front().before.inverse();
  size_t next_move = 0;
  for (size_t k = 0; k < result.log.size(); ++k) {
    const SessionTick& tick = result.log[k];
    while (next_move < moves.size() && moves[next_move].first_tick <= k)
      tick_oMr = moves[next_move++].rMo.inverse();
    if (!tick.drawing) {
      stroke = -2;
      continue;
    }
    if (tick.stroke != stroke) result.planned_paths.emplace_back();
    stroke = tick.stroke;
    result.planned_paths.back().push_back((tick_oMr * tick.pen_position).head<2>());
  }
  const FrontView& view = config.front_view;
  result.view = view;
  result.expected = pathImage(result.expected_paths, view, config.expected_stroke_width);
  result.planned = pathImage(result.planned_paths, view, config.expected_stroke_width);
  result.expected_vs_planned = compareDrawings(result.expected, result.planned, view);
  const bool have_input = config.reference.isImage() || !config.reference.paths.empty();
  if (have_input) {
    result.input = referenceImage(config.reference, view, config.expected_stroke_width);
    result.input_vs_planned = compareDrawings(result.input, result.expected, view);
  }
  if (truth) {
    // The true ink, finer than any camera: what the twin judges by.
    FrontView& fine = result.truth_view;
    fine = view;
    fine.px_per_mm = config.truth_px_per_mm;
    result.truth = truthFrontView(
        truth->inkImage(), [truth](const Eigen::Vector2d& p) { return truth->inkPixel(p); }, fine);
    result.truth_expected = pathImage(result.expected_paths, fine, config.expected_stroke_width);
    result.expected_vs_truth = compareDrawings(result.truth_expected, result.truth, fine);
    if (have_input) {
      result.truth_input = referenceImage(config.reference, fine, config.expected_stroke_width);
      result.input_vs_truth = compareDrawings(result.truth_input, result.truth, fine);
    }
    result.truth_breaks = strokeBreaks(result.expected_paths, result.truth.ink, fine,
                                       halfLineWidthMm(result.truth, fine), config.breaks);
  }
  if (result.camera_after.image.empty()) return;
  // The final picture's dots, searched at any size (the picture may be
  // taken closer than the estimate's); when they are not all seen in a
  // picture taken where the estimate's were, the sheet has not moved since.
  std::array<Eigen::Vector2d, 4> dots;
  if (!findDotsAtAnySize(result.camera_after.image, config.sheet_estimation.dots, dots)) {
    // (The sheet found from a place of the search: its dots' pixels are
    // not those of a picture from the initial pose.)
    const bool same_view = result.final_picture_pose != "close" && result.sheet_search.empty() &&
                           result.sheet.frames > 0 &&
                           result.camera_after.image.size() == result.camera_before.image.size();
    if (!same_view) return;
    dots = result.sheet.dot_pixels;
  }
  result.final_picture_mm_per_px = paperPerPixelMm(dots, config.sheet);
  result.drawn_front_view = warpToFrontView(result.camera_after.image, dots, view);
  result.drawn = drawnImage(result.drawn_front_view, view, config.ink_threshold);
  result.expected_vs_drawn = compareDrawings(result.expected, result.drawn, view);
  if (have_input) result.input_vs_drawn = compareDrawings(result.input, result.drawn, view);
  result.drawn_breaks = strokeBreaks(result.expected_paths, result.drawn.ink, view,
                                     halfLineWidthMm(result.drawn, view), config.breaks);
  // What a completion would draw again (after its last pass, when it ran).
  result.completion_remaining =
      missingStretches(result.expected_paths, result.drawn.ink, view, config.completion.stretches);
}

}  // namespace baxter
