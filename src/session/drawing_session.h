// One drawing from start to finish, the thesis's Algorithm 5, on any
// backend: the initial pose, the sheet from the hand camera, a reach check
// before any motion, each stroke drawn by a controller, back to the initial
// pose, the final picture, and the expected, planned and drawn pictures
// compared.
#pragma once

#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "backend/robot_backend.h"
#include "backend/simulation_truth.h"
#include "control/controller_config.h"
#include "control/drawing_controller.h"
#include "control/force_band.h"
#include "evaluation/drawing_evaluation.h"
#include "evaluation/stroke_breaks.h"
#include "model/joint_poses.h"
#include "model/robot_model.h"
#include "planning/input_reference.h"
#include "planning/pen_trajectory.h"
#include "planning/stroke_timing.h"
#include "session/final_picture.h"
#include "session/rig_calibration.h"
#include "session/sheet_estimate_choice.h"
#include "session/sheet_search.h"
#include "session/sheet_tracking.h"
#include "session/stroke_completion.h"
#include "vision/dot_tracker.h"
#include "vision/sheet_estimation.h"

namespace baxter {

struct SessionConfig {
  BothArms initial_pose;  // where the arms start and end (drawing_ready)
  // The picture that judges the drawing, and where the left arm's IK for it
  // starts (models/poses.yaml's final_picture when it has one).
  FinalPictureConfig final_picture;
  JointVector final_picture_seed = JointVector::Zero();
  SheetConfig sheet;  // the sheet's layout (dots) as the robot knows it
  SheetEstimationConfig sheet_estimation;
  SheetSearchConfig sheet_search;  // where else the camera looks when the dots are not all seen
  // How the sheet's pose is had (the camera, touch, both, given), and the
  // controller the pen touches with (its type sheet_estimate.touch_controller).
  SheetEstimateChoice sheet_estimate;
  ControllerConfig touch_controller;
  FrontView front_view;  // the sheet's drawing zone (frontViewOf)
  // The same zone for the twin's true ink, finer than the camera sees it.
  double truth_px_per_mm = 4.0;
  StrokeBreakConfig breaks;  // how breaks, corners and overshoot are looked for
  // The drawing the input asks for (StrokePlan::reference): the expected
  // pictures from the input itself. Empty: none (a report rebuilt from a
  // recording).
  InputReference reference;
  double expected_stroke_width = 0.002;  // m, of the expected and planned pictures
  int ink_threshold = 150;               // grey level below which the front view is ink
  double move_joint_speed = 0.4;         // rad/s, the largest joint speed of moves between phases
  double settle_time = 0.5;              // s, held after each move
  // Between strokes the trajectory comes to rest above the next stroke's
  // first point, at the hover and at the landing height (PenSample::settle):
  // the session holds each of those targets until the measured pen tip has
  // stayed within settle_distance of it and slower than settle_speed for
  // settle_dwell, for at most settle_timeout. An arm that lags and swings
  // (the thesis's torque gains) otherwise comes down on the paper out of
  // its swing, centimetres from where it should. settle_distance 0: never
  // waits.
  double settle_distance = 0.01;  // m
  double settle_speed = 0.01;     // m/s
  double settle_dwell = 0.1;      // s
  double settle_timeout = 2.0;    // s
  // Each stroke's first point is held until the controller's own pressing
  // force estimate has reached the band's lower force (contact_detection_force
  // for a controller that sets no force) for landing_dwell, for at most
  // landing_timeout: the pen is on the paper with the band's force before it
  // moves along the stroke, however the arm lags. landing_timeout 0: never
  // waits.
  double landing_dwell = 0.02;   // s
  double landing_timeout = 1.0;  // s
  ForceBand pen_force_band;      // the band the pen force is judged against (penForceBand)
  // N: without the simulation's truth, the pen counts as touching while the
  // controller's force estimate is above this.
  double contact_detection_force = 1.75;
  double reach_tolerance = 0.001;  // m, an IK solution must come this close
  // The passes that draw the missing stretches again after the drawing
  // (none by default), and how those stretches are timed: the drawing's
  // own timing, at the completion's speed.
  CompletionConfig completion;
  StrokeTimingConfig completion_timing;
  SheetTrackingConfig sheet_tracking;  // the sheet followed between strokes
};

// One control tick as the logs keep it.
struct SessionTick {
  double time = 0.0;
  JointVector q = JointVector::Zero(), q_desired = JointVector::Zero(), dq = JointVector::Zero();
  JointVector effort = JointVector::Zero(), commanded_torque = JointVector::Zero();
  Eigen::Vector3d pen_position = Eigen::Vector3d::Zero();    // m, robot base frame, measured
  Eigen::Vector3d pen_reference = Eigen::Vector3d::Zero();   // m, robot base frame
  Eigen::Vector3d force_in_sheet = Eigen::Vector3d::Zero();  // N
  double normal_force = 0.0;                                 // N, the controller's pressing force estimate
  double true_force = 0.0;     // N, from the simulation's truth (0 on the robot)
  double height_offset = 0.0;  // m
  bool drawing = false;
  bool contact = false;
  int stroke = -1;
};

// What a session reports on its way (phase, fraction done, robot time).
struct SessionProgress {
  std::string phase;
  double fraction = 0.0;
  double time = 0.0;
};

// What kept a session from its drawing or from the picture that judges it,
// with the robot unharmed and holding where it was.
enum class SessionFailure {
  kNone,
  kSheetNotFound,    // the hand camera did not find the sheet's four dots
  kOutOfReach,       // a point of the drawing is out of the right arm's reach
  kNoFinalPicture,   // the hand camera gave no picture of the finished drawing
  kSheetNotTouched,  // the pen did not find the paper under one of the three dots it was to touch
};

inline constexpr SessionFailure kSessionFailures[] = {
    SessionFailure::kSheetNotFound, SessionFailure::kOutOfReach, SessionFailure::kNoFinalPicture,
    SessionFailure::kSheetNotTouched};

// A failure's name as metrics.json has it ("sheet_not_found", ...; "" for
// none).
inline const char* failureName(SessionFailure failure) {
  switch (failure) {
    case SessionFailure::kNone:
      return "";
    case SessionFailure::kSheetNotFound:
      return "sheet_not_found";
    case SessionFailure::kOutOfReach:
      return "out_of_reach";
    case SessionFailure::kNoFinalPicture:
      return "no_final_picture";
    case SessionFailure::kSheetNotTouched:
      return "sheet_not_touched";
  }
  return "";
}

// One place the hand camera looked for the sheet from (SheetSearchConfig).
struct SheetSearchPlace {
  // The camera's move from the initial pose, in the camera's frame
  // (sheetSearchMoves); the identity for the initial pose.
  Eigen::Isometry3d move = Eigen::Isometry3d::Identity();
  bool reached = true;  // false: out of the left arm's reach, not looked from
  bool found = false;   // the four dots, from here
  std::string outcome;  // what the search saw (SheetNotFound's message)
  SheetEstimate seen;   // its last picture and what was found in it
};

struct SessionResult {
  bool completed = false;  // false: stopped early, see stop_reason
  std::string stop_reason;
  // The session failed before any motion (the dots, the reach) or after
  // the drawing (no final picture): completed is false, stop_reason says
  // why, and what was taken so far (the sheet estimate's pictures) is kept.
  SessionFailure failure = SessionFailure::kNone;
  // The backend stopped the robot (RobotState::fault): the session ended
  // where it was, without the final picture and its evaluation.
  bool robot_fault = false;
  // The signal (SIGINT, SIGTERM) that stopped the session where it was, 0
  // when none did.
  int interrupted_by = 0;
  // The sheet's pose the drawing used (sheet.rMo) and, from the camera,
  // its pictures; with SheetEstimateChoice::kGiven the given pose and no
  // pictures.
  SheetEstimate sheet;
  // How it was had (sheetEstimateMethodName), and with a touch: the pose
  // before the touch (the camera's or the given one, as believed) and the
  // three contacts (robot base frame; upper-left, upper-right, lower-left).
  std::string sheet_method = "visual";
  std::string touch_points;  // what was touched: "dots" or "drawing" ("" without a touch)
  Eigen::Isometry3d sheet_before_touch = Eigen::Isometry3d::Identity();
  bool touched = false;
  std::array<Eigen::Vector3d, 3> touch_contacts{};
  std::array<double, 3> touch_forces{};  // N, the pressing force estimate at each contact
  double touch_time_s = 0.0;             // robot time spent touching
  // The places the camera looked from when the initial pose did not show
  // the four dots, the initial pose first; empty when it did.
  std::vector<SheetSearchPlace> sheet_search;
  CameraFrame camera_before;
  CameraFrame camera_after;
  // Where camera_after was taken: "close" (FinalPictureConfig's pose and
  // mode) or "initial" (the initial pose, the estimate's window); with why
  // when the close pose was wanted and could not be used.
  std::string final_picture_pose;
  std::string final_picture_note;
  // The place of the sheet search (sheetSearchMoves from the close pose,
  // from 1) the close picture was taken from when the close pose itself
  // did not show the four dots; 0 when it did or none did.
  int final_picture_search_place = 0;
  // The paper one pixel of camera_after covers at the sheet's dots, mm
  // (evaluate(); 0: the dots were not found).
  double final_picture_mm_per_px = 0.0;
  std::vector<SessionTick> log;
  SheetPolylines expected_paths;  // sheet frame, m
  SheetPolylines planned_paths;
  FrontView view;  // the front view of expected, planned and drawn
  DrawingImage expected, planned, drawn;
  cv::Mat drawn_front_view;
  DrawingComparison expected_vs_planned;
  DrawingComparison expected_vs_drawn;
  StrokeBreakSummary drawn_breaks;  // along the expected strokes, in the camera's front view
  // In the twin: its true ink in a front view at truth_px_per_mm, the
  // expected drawing at the same scale, and how they compare. Empty on the
  // robot.
  FrontView truth_view;
  DrawingImage truth, truth_expected;
  DrawingComparison expected_vs_truth;
  StrokeBreakSummary truth_breaks;
  // The input's own drawing (SessionConfig::reference) in the front view and
  // in the truth's, and the three comparisons against it: what planning
  // loses or adds (input vs the planned strokes, `expected`), and the whole
  // (input vs the camera's drawing, and vs the true ink). Empty without a
  // reference.
  DrawingImage input, truth_input;
  DrawingComparison input_vs_planned, input_vs_drawn, input_vs_truth;
  double drawing_time_s = 0.0;  // robot time spent following the trajectory
  double session_time_s = 0.0;  // robot time of the whole session
  // Of drawing_time_s, the time held above the strokes for the arm to settle
  // (SessionConfig::settle_distance), and how many of those holds ran into
  // settle_timeout.
  double settle_wait_s = 0.0;
  int settle_timeouts = 0;
  double landing_wait_s = 0.0;  // s held at the strokes' first points for the landing force
  int landing_timeouts = 0;     // landings that never reached it
  // Computer time of one controller update while drawing (steady clock),
  // mean and the slowest: the budget a control tick leaves on a robot.
  double controller_update_us_mean = 0.0;
  double controller_update_us_max = 0.0;
  // Completing the drawing (SessionConfig::completion): each pass's look and
  // what it drew again, the camera's drawing before the first, and the
  // stretches the camera finds missing in the final picture (after the
  // last pass; without a completion, what one would draw).
  std::vector<CompletionPass> completion;
  DrawingImage first_pass_drawn;
  std::vector<MissingStretch> completion_remaining;
  // Where the pen found the paper while drawing, along the sheet's z from
  // the estimate (mm, positive beyond it; NaN: too little contact to say):
  // the stretches are drawn there when it is at least
  // CompletionConfig::min_paper_offset off.
  double completion_paper_offset_mm = std::numeric_limits<double>::quiet_NaN();
  // Following the sheet between strokes (SessionConfig::sheet_tracking): the
  // pictures looked at, those that did not show the four dots, and each move
  // seen (sheet.rMo is then the last one's).
  int sheet_track_pictures = 0;
  int sheet_track_misses = 0;
  std::vector<SheetMoveSeen> sheet_moves;
};

class DrawingSession {
 public:
  // truth may be null (a real robot); the session then measures nothing it
  // cannot.
  DrawingSession(RobotBackend& robot, const RobotModel& model, SessionConfig config,
                 const SimulationTruth* truth = nullptr);

  // Runs the whole drawing. When the dots are not found or a part of the
  // drawing is out of reach it returns before any motion, with failure set
  // and the pictures taken so far; a controller's safe stop, a robot fault
  // or a stop request ends the drawing early. Either way completed is false
  // and stop_reason says why. Throws only on an empty trajectory.
  SessionResult run(const PenTrajectory& trajectory, DrawingController& controller,
                    const std::function<void(const SessionProgress&)>& progress = {});

  // Step 7 alone: the expected, planned (from the log) and drawn (from
  // camera_after) pictures of a result and their comparisons. run() calls
  // it; a report rebuilt from a recording calls it again.
  // With the twin's truth, its true ink is judged too.
  static void evaluate(SessionResult& result, const PenTrajectory& trajectory, const SessionConfig& config,
                       const SimulationTruth* truth = nullptr);

  // Steps 2-3 with the search (SheetSearchConfig), the arms where step 1
  // left them: the estimate from the left arm's pose, or from the first
  // place of the search that shows the four dots (the left arm back at the
  // initial pose afterwards). Throws SheetNotFound with the initial pose's
  // pictures; result.sheet_search keeps every place's.
  SheetEstimate findSheet(SessionResult& result,
                          const std::function<void(const SessionProgress&)>& progress = {});

  // The looks of a hand-eye calibration (RigCalibrationConfig): both arms to
  // the initial pose, the sheet from there, then from each of handEyeMoves
  // about the sheet's centre as the first look saw it; each look's sheet in
  // the camera's frame and the hand's pose (hand_chain: the left arm's chain
  // to the frame the camera is mounted on, at the measured joints). The
  // left arm back at the initial pose afterwards; a turn out of the arm's
  // reach is tried at half its angle. When the first look does not find the
  // dots, the sheet search's places are looked from (SheetSearchConfig) and
  // the views turned about the first that shows them, after the failed
  // first look; when none does, the first look is the only one.
  std::vector<HandEyeView> handEyeViews(const ArmChain& hand_chain, const RigCalibrationConfig& calibration,
                                        const std::function<void(const SessionProgress&)>& progress = {});

  // The first sample of the trajectory that the right arm cannot reach with
  // the pen perpendicular to the sheet, as a message; empty when all can.
  std::string checkReach(const PenTrajectory& trajectory, const Eigen::Isometry3d& rMo) const;

 private:
  void moveRightArmTo(const JointVector& target, const std::function<void(const SessionProgress&)>& progress,
                      const std::string& phase);
  void hold(double seconds);
  void moveLeftArmTo(const JointVector& target);
  // Moves the hand camera to each place of the sheet search in turn
  // (sheetSearchMoves, from the camera where the left arm's joints `from`
  // put it) and calls look there, or with reached false for a place out of
  // the arm's reach, until look returns true; returns that place's index,
  // -1 when none did. The arm stays at the last place.
  int lookFromSearchPlaces(const JointVector& from,
                           const std::function<bool(const Eigen::Isometry3d& move, bool reached)>& look);
  // Step 6: the final picture (FinalPictureConfig), the left arm back at the
  // initial pose afterwards; false when the camera gave none.
  bool takeFinalPicture(const Eigen::Isometry3d& rMo, SessionResult& result,
                        const std::function<void(const SessionProgress&)>& progress);
  void penUpAndStop(const Eigen::Isometry3d& rMo);
  // Step 5: from above the trajectory's first point, each of its samples
  // followed by the controller and logged (phase names the progress). False
  // when the controller stopped it (result.completed false, stop_reason
  // set), the pen lifted 5 cm.
  // Before a stroke (SessionConfig::sheet_tracking): the dots in the hand
  // camera's picture and the sheet's move in its plane since the first such
  // picture; when it has moved (more than the tracking's thresholds since
  // the last move taken), rMo and result.sheet.rMo are moved with it, the
  // move is recorded, and it returns true.
  bool trackSheet(SessionResult& result, Eigen::Isometry3d& rMo, const RobotState& state);
  bool drawTrajectory(const PenTrajectory& trajectory, DrawingController& controller,
                      const Eigen::Isometry3d& rMo, SessionResult& result,
                      const std::function<void(const SessionProgress&)>& progress, const std::string& phase);
  // Step 6b (SessionConfig::completion): the passes that compare the final
  // picture with the plan and draw the missing stretches again, each
  // followed by a new final picture; false when the camera gave none.
  bool completeDrawing(const PenTrajectory& trajectory, DrawingController& controller,
                       const Eigen::Isometry3d& rMo, SessionResult& result,
                       const std::function<void(const SessionProgress&)>& progress);
  // Steps 2-3 as SheetEstimateChoice says: the camera's estimate (findSheet)
  // or the given pose, as believed (result.sheet, sheet_before_touch).
  // Throws SheetNotFound as findSheet.
  void estimateSheet(SessionResult& result, const std::function<void(const SessionProgress&)>& progress);
  // Then, for touch and visual_then_touch, the three touches and the
  // estimate they give; throws SheetNotTouched (the right arm back at the
  // initial pose) when the pen finds no paper.
  void touchSheet(SessionResult& result, const PenTrajectory& trajectory,
                  const std::function<void(const SessionProgress&)>& progress);
  // Reads the state; throws RobotFault when the backend has stopped the robot.
  void readChecked(RobotState& state);
  void waitChecked();

  RobotBackend& robot_;
  SessionConfig config_;
  const SimulationTruth* truth_;
  ArmChain pen_chain_;
  ArmChain camera_chain_;
  // While following a trajectory, the robot time it started (for the
  // drawing time of a session stopped on the way); NaN otherwise.
  static constexpr double kNotDrawing = std::numeric_limits<double>::quiet_NaN();
  double drawing_since_ = kNotDrawing;
  // The sheet followed between strokes: the dots, the camera's first sight
  // of the sheet and the move taken since.
  DotTracker track_dots_;
  bool have_track_reference_ = false;
  Eigen::Isometry3d track_reference_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d track_applied_ = Eigen::Isometry3d::Identity();
  double update_us_total_ = 0.0;  // the controller's updates of the session, their computer time
  size_t updates_ = 0;
};

}  // namespace baxter
