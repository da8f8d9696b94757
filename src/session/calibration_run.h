// Calibrating the rig on a robot (session/rig_calibration.h): the hand-eye
// looks, the marks drawn with the camera so calibrated, and where the
// camera finds them.
#pragma once

#include <Eigen/Geometry>
#include <functional>
#include <string>
#include <vector>

#include "backend/robot_backend.h"
#include "backend/simulation_truth.h"
#include "control/controller_config.h"
#include "evaluation/drawing_evaluation.h"
#include "model/robot_model.h"
#include "model/scene_config.h"
#include "planning/stroke.h"
#include "planning/stroke_timing.h"
#include "session/drawing_session.h"
#include "session/rig_calibration.h"
#include "vision/hand_eye.h"

namespace baxter {

// One mark: where it was to be drawn and where the camera found it (the
// centre of the circle fitted to its ink; sheet frame, m).
struct CalibrationMark {
  Eigen::Vector2d planned = Eigen::Vector2d::Zero();
  bool found = false;
  Eigen::Vector2d seen = Eigen::Vector2d::Zero();
  double radius = 0.0;  // m, of the fitted circle
};

// The marks' places (sheet frame, m): the corners of the config's
// rectangle about centre and centre itself.
std::vector<Eigen::Vector2d> calibrationMarkPlaces(const RigCalibrationConfig& config,
                                                   const Eigen::Vector2d& centre);
// The corners of the drawing's bounding box grown by config.marks_margin
// (the drawing follows on the same sheet, away from them), kept 16 mm
// inside the drawing zone (the dots' corners and the zone's edge, where
// the front view ends).
std::vector<Eigen::Vector2d> calibrationMarkPlacesAround(const RigCalibrationConfig& config,
                                                         const std::vector<Stroke>& drawing,
                                                         const SheetConfig& sheet);
// The marks' strokes: a circle of config.mark_diameter about each place.
std::vector<Stroke> calibrationMarkStrokes(const RigCalibrationConfig& config,
                                           const std::vector<Eigen::Vector2d>& places);

// Each mark in a front view's ink (drawnImage): the largest piece of ink
// within config.mark_search of its place, and the circle fitted to it
// (found false when there is none, or its circle is not within half a
// radius of the mark's).
std::vector<CalibrationMark> findCalibrationMarks(const cv::Mat& ink, const FrontView& view,
                                                  const std::vector<Eigen::Vector2d>& places,
                                                  const RigCalibrationConfig& config);

// What the found marks say: their mean offset from their places (sheet
// frame, m), the turn of their pattern about its centre (rad, least
// squares), and the largest distance of a mark from its place moved by
// the offset (m).
struct MarkFit {
  int marks = 0;
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();
  double turn = 0.0;
  double residual = 0.0;
};
MarkFit fitCalibrationMarks(const std::vector<CalibrationMark>& marks);

struct RigCalibrationRun {
  bool calibrated = false;
  std::string failure;         // why not, when not
  RigCalibration before;       // what the model (or the calibration run with) had
  RigCalibration calibration;  // what was found
  std::vector<HandEyeView> views;
  HandEyeSolution hand_eye;
  std::vector<CalibrationMark> marks;
  MarkFit mark_fit;
  SessionResult marks_session;  // the marks' drawing, with its final picture
  double time_s = 0.0;          // robot time of the whole calibration
};

// What calibrating needs beside the robot.
struct RigCalibrationSetup {
  RobotBackend* robot = nullptr;
  // As the robot has it, uncalibrated: the pen tip offset found is relative
  // to this model's tip (a model already calibrated would count it twice).
  const RobotModel* model = nullptr;
  SessionConfig session;        // the drawing's session settings (its sheet estimate and touch)
  ControllerConfig controller;  // the marks are drawn with it
  StrokeTimingConfig timing;    // their timing (at config.max_speed)
  RigCalibrationConfig config;
  std::vector<Eigen::Vector2d> mark_places;
  const SimulationTruth* truth = nullptr;
  std::function<void(const SessionProgress&)> progress;
};

// The whole calibration on the robot, the arms back at the initial pose
// afterwards. A sheet not found, views that do not determine the mount or
// marks not found end it with calibrated false and failure saying why,
// the pictures kept. Throws RobotFault and Interrupted as a session does.
RigCalibrationRun calibrateRig(const RigCalibrationSetup& setup);

}  // namespace baxter
