#include "session/drawing_run.h"

#include <algorithm>
#include <stdexcept>

#include "control/controller_factory.h"
#include "planning/stroke_files.h"

namespace baxter {

StrokeSource strokeSource(const DrawingSetup& s) {
  const DrawingInput& in = s.input;
  StrokeSource source;
  source.kind = in.kind;
  if (in.kind != StrokeInputKind::kShape) {
    source.path = in.path;
    return source;
  }
  ShapeSpec& shape = source.shape;
  shape.kind = in.shape;
  switch (in.shape) {
    case ShapeKind::kRectangle:
      shape.width = in.width_mm / 1000.0;
      shape.height = in.height_mm / 1000.0;
      break;
    case ShapeKind::kBoard:
      shape.size = in.width_mm / 1000.0;
      break;
    case ShapeKind::kSmiley:
      shape.size = in.size_mm / 1000.0;
      break;
    case ShapeKind::kCircle:
    case ShapeKind::kCross:
    case ShapeKind::kCircleMark:
      shape.size = in.diameter_mm / 1000.0;
      break;
  }
  return source;
}

StrokePlanConfig strokePlanConfig(const DrawingSetup& s) {
  StrokePlanConfig config;
  config.centre = Eigen::Vector2d(s.input.centre_mm[0], s.input.centre_mm[1]) / 1000.0;
  if (s.input.kind != StrokeInputKind::kShape) {
    if (s.input.mm_per_px > 0) {
      config.metres_per_pixel = s.input.mm_per_px / 1000.0;
    } else {
      config.fit_size = Eigen::Vector2d(s.input.size_mm / 1000.0, 0.0);
    }
  }
  StrokeExtractionConfig& e = config.extraction;
  e.threshold = s.input.threshold;
  e.tracing = s.input.tracing;
  e.spur_length_px = s.input.spur_length_px;
  e.speck_length_px = s.input.speck_length_px;
  e.junction_merge_px = s.input.junction_merge_px;
  e.simplify_tolerance_px = s.input.simplify_tolerance_px;
  config.svg_tolerance = s.input.svg_tolerance;
  config.ordering = s.planning.order;
  StrokeTimingConfig& t = config.timing;
  t.method = s.planning.timing;
  t.period = s.control_period;
  t.max_drawing_speed = s.planning.max_speed;
  t.max_acceleration = s.planning.max_acceleration;
  t.hover_height = s.planning.hover_height;
  t.landing_height = std::min(s.planning.landing_height, t.hover_height);
  t.landing_speed = s.planning.landing_speed;
  t.pen_up_speed = s.planning.travel_speed;
  t.corner_deviation = s.planning.corner_deviation;
  t.travel_corner_deviation = s.planning.travel_corner_deviation;
  t.max_step = s.planning.max_step;
  config.sheet = s.sheet;
  return config;
}

SessionConfig sessionConfig(const DrawingSetup& setup, const JointPoses& poses) {
  SessionConfig config;
  config.initial_pose = poses.get(setup.initial_pose);
  config.final_picture = setup.final_picture;
  config.sheet_search = setup.sheet_search;
  config.sheet_estimate = setup.sheet_estimate;
  // The touch controller with its own defaults: the drawing controller's
  // settings (a lighter pressing force, say) are not the touch's.
  config.touch_controller = ControllerConfig{};
  config.touch_controller.type = setup.sheet_estimate.touch_controller;
  if (poses.has("final_picture")) config.final_picture_seed = poses.get("final_picture").left;
  config.completion = setup.completion;
  config.sheet_tracking = setup.sheet_tracking;
  config.completion_timing = strokePlanConfig(setup).timing;
  if (setup.completion.max_speed > 0) config.completion_timing.max_drawing_speed = setup.completion.max_speed;
  config.sheet = setup.sheet;
  config.front_view = frontViewOf(config.sheet);
  config.pen_force_band = penForceBand(setup.controller);
  config.settle_distance = setup.planning.settle_distance;
  config.settle_timeout = setup.planning.settle_timeout;
  config.landing_dwell = setup.planning.landing_dwell;
  config.landing_timeout = setup.planning.landing_timeout;
  // Half the velocity band's lower edge, whichever controller runs: the
  // contact flag of the log as it has always been.
  config.contact_detection_force = setup.controller.velocity.contact_force_min / 2;
  return config;
}

StrokePlan planScenario(const DrawingSetup& setup) {
  return planStrokes(strokeSource(setup), strokePlanConfig(setup));
}

std::string failureOf(const SessionResult& session, const std::vector<std::string>& violations) {
  if (session.failure != SessionFailure::kNone) return failureName(session.failure);
  if (session.interrupted_by != 0) return "interrupted";
  if (session.robot_fault) return "robot_fault";
  if (!session.completed) return "safe_stop";
  if (!violations.empty()) return "bounds_missed";
  return "";
}

DrawingRunResult runDrawing(const Scenario& scenario, StrokePlan plan, const DrawingRunSetup& setup) {
  if (!setup.robot || !setup.model || !setup.poses)
    throw std::logic_error("runDrawing: the robot, its model and its poses are needed");
  DrawingRunResult run;
  run.plan = std::move(plan);
  const RobotModel calibrated =
      setup.calibration ? calibratedModel(*setup.model, *setup.calibration) : *setup.model;
  std::unique_ptr<DrawingController> controller =
      makeController(scenario.controller, calibrated.armChain("base", "right_pen_tip"));
  SessionConfig config = sessionConfig(scenario, *setup.poses);
  config.reference = run.plan.reference;
  config.front_view.blanked_marks = setup.blanked_marks;
  DrawingSession session(*setup.robot, calibrated, config, setup.truth);
  run.session = session.run(run.plan.trajectory, *controller, setup.progress);

  RunContext& context = run.context;
  context.scenario = &scenario;
  context.effective_scenario = effectiveScenarioText(scenario);
  context.strokes_svg = strokesSvg(run.plan.strokes, scenario.sheet);
  if (setup.truth) {
    context.have_truth = true;
    context.true_rMo = setup.truth->trueSheetPose();
  }
  run.metrics = drawingMetrics(run.session, context);
  run.metrics["backend"] = setup.robot->description();
  run.metrics["calibration_applied"] = setup.calibration != nullptr;
  if (setup.calibration)
    addCalibrationMetrics(run.metrics, *setup.calibration, modelCalibration(*setup.model), setup.truth);
  if (run.session.failure == SessionFailure::kSheetNotFound) {
    // No estimate to judge: the truth's comparison would be with nothing.
    for (const char* key : {"plane_position_error_mm", "plane_normal_error_deg", "plane_height_error_mm",
                            "plane_height_offset_mm", "plane_yaw_error_deg", "sheet_residual_px"}) {
      if (run.metrics.contains(key)) run.metrics[key] = nullptr;
    }
  }
  // A drawing that never was, or was never seen, misses no bound: its
  // failure is the one thing to say.
  if (run.session.failure == SessionFailure::kNone) run.violations = boundViolations(run.metrics, scenario);
  return run;
}

RigCalibrationRun calibrateForScenario(const Scenario& scenario, const DrawingRunSetup& setup,
                                       const std::vector<Eigen::Vector2d>& places) {
  if (!setup.robot || !setup.model || !setup.poses)
    throw std::logic_error("calibrateForScenario: the robot, its model and its poses are needed");
  RigCalibrationSetup calibration;
  calibration.robot = setup.robot;
  calibration.model = setup.model;
  calibration.session = sessionConfig(scenario, *setup.poses);
  calibration.controller = scenario.controller;
  calibration.timing = strokePlanConfig(scenario).timing;
  calibration.config = scenario.calibration;
  calibration.mark_places = places;
  calibration.truth = setup.truth;
  calibration.progress = setup.progress;
  return calibrateRig(calibration);
}

void addCalibrationMetrics(nlohmann::json& metrics, const RigCalibration& calibration,
                           const RigCalibration& model, const SimulationTruth* truth) {
  auto list = [](const Eigen::Vector3d& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); };
  metrics["calibration_hand_camera_xyz_mm"] = list(calibration.hand_camera_xyz_mm);
  metrics["calibration_hand_camera_rpy_deg"] = list(calibration.hand_camera_rpy_deg);
  metrics["calibration_pen_tip_offset_mm"] = list(calibration.pen_tip_offset_mm);
  const Eigen::Isometry3d change = model.handCamera().inverse() * calibration.handCamera();
  metrics["calibration_camera_change_mm"] = change.translation().norm() * 1000.0;
  metrics["calibration_camera_change_deg"] = Eigen::AngleAxisd(change.linear()).angle() * 180.0 / M_PI;
  metrics["calibration_views"] = calibration.views;
  metrics["calibration_sheet_spread_mm"] = calibration.sheet_spread_mm;
  metrics["calibration_sheet_spread_deg"] = calibration.sheet_spread_deg;
  metrics["calibration_marks"] = calibration.marks;
  metrics["calibration_marks_residual_mm"] = calibration.marks_residual_mm;
  metrics["calibration_marks_turn_deg"] = calibration.marks_turn_deg;
  if (!truth) return;
  // The twin's truth: how far the mount and the tip are from what they
  // truly are, with the calibration and with the model alone.
  const Eigen::Isometry3d mount = truth->trueHandCameraMount();
  auto mountError = [&](const RigCalibration& c, const char* mm, const char* deg) {
    const Eigen::Isometry3d error = mount.inverse() * c.handCamera();
    metrics[mm] = error.translation().norm() * 1000.0;
    metrics[deg] = Eigen::AngleAxisd(error.linear()).angle() * 180.0 / M_PI;
  };
  mountError(calibration, "calibration_camera_error_mm", "calibration_camera_error_deg");
  mountError(model, "calibration_camera_error_before_mm", "calibration_camera_error_before_deg");
  const Eigen::Vector3d tip = truth->truePenTipOffset() * 1000.0;
  const Eigen::Vector3d error = calibration.pen_tip_offset_mm - tip;
  metrics["calibration_pen_tip_error_mm"] = error.norm();
  metrics["calibration_pen_tip_error_across_mm"] = error.head<2>().norm();
  metrics["calibration_pen_tip_error_before_mm"] = (model.pen_tip_offset_mm - tip).norm();
}

}  // namespace baxter
