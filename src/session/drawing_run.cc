#include "session/drawing_run.h"

#include <sstream>
#include <stdexcept>

#include "control/controller_factory.h"
#include "planning/stroke_files.h"

namespace baxter {

std::string strokeInput(const Scenario& s) {
  const DrawingInput& in = s.input;
  if (in.kind != "shape") return in.path;
  std::ostringstream spec;
  spec << "shape:";
  if (in.shape == "rectangle")
    spec << "rectangle:" << in.width_mm << "x" << in.height_mm;
  else if (in.shape == "circle")
    spec << "circle:" << in.diameter_mm;
  else if (in.shape == "smiley")
    spec << "smiley:" << in.size_mm;
  else if (in.shape == "board")
    spec << "board:" << in.width_mm;
  else if (in.shape == "cross")
    spec << "cross:" << in.diameter_mm;
  else
    spec << "circle-mark:" << in.diameter_mm;
  return spec.str();
}

StrokePlanConfig strokePlanConfig(const Scenario& s) {
  StrokePlanConfig config;
  config.centre = Eigen::Vector2d(s.input.centre_mm[0], s.input.centre_mm[1]) / 1000.0;
  if (s.input.kind != "shape") {
    if (s.input.mm_per_px > 0) {
      config.metres_per_pixel = s.input.mm_per_px / 1000.0;
    } else {
      config.fit_size = Eigen::Vector2d(s.input.size_mm / 1000.0, 0.0);
    }
  }
  config.extraction.threshold = s.input.threshold;
  config.ordering = s.planning.order == "keep"       ? StrokeOrdering::kAsGiven
                    : s.planning.order == "optimise" ? StrokeOrdering::kShortestTravel
                                                     : StrokeOrdering::kAutomatic;
  StrokeTimingConfig& t = config.timing;
  t.method = s.planning.timing == "thesis" ? TimingMethod::kThesisConstantSpeed : TimingMethod::kSpeedProfile;
  t.period = s.twin.control_period;
  t.max_drawing_speed = s.planning.max_speed;
  t.max_acceleration = s.planning.max_acceleration;
  t.hover_height = s.planning.hover_height;
  t.landing_height = std::min(t.landing_height, t.hover_height);
  t.pen_up_speed = s.planning.travel_speed;
  config.sheet = s.twin.scene.sheet;
  return config;
}

SessionConfig sessionConfig(const Scenario& scenario, const JointPoses& poses) {
  SessionConfig config;
  config.initial_pose = poses.get(scenario.twin.initial_pose);
  config.sheet = scenario.twin.scene.sheet;
  config.front_view = frontViewOf(config.sheet);
  config.pen_force_band = penForceBand(scenario.controller);
  // Half the velocity band's lower edge, whichever controller runs: the
  // contact flag of the log as it has always been.
  config.contact_detection_force = scenario.controller.velocity.contact_force_min / 2;
  return config;
}

StrokePlan planScenario(const Scenario& scenario) {
  return planStrokes(strokeInput(scenario), strokePlanConfig(scenario));
}

DrawingRunResult runDrawing(const Scenario& scenario, StrokePlan plan, const DrawingRunSetup& setup) {
  if (!setup.robot || !setup.model || !setup.poses)
    throw std::logic_error("runDrawing: the robot, its model and its poses are needed");
  DrawingRunResult run;
  run.plan = std::move(plan);
  std::unique_ptr<DrawingController> controller =
      makeController(scenario.controller, setup.model->armChain("base", "right_pen_tip"));
  DrawingSession session(*setup.robot, *setup.model, sessionConfig(scenario, *setup.poses), setup.truth);
  run.session = session.run(run.plan.trajectory, *controller, setup.progress);

  RunContext& context = run.context;
  context.scenario = &scenario;
  context.effective_scenario = effectiveScenarioText(scenario);
  context.strokes_svg = strokesSvg(run.plan.strokes, scenario.twin.scene.sheet);
  if (setup.truth) {
    context.have_truth = true;
    context.true_rMo = setup.truth->trueSheetPose();
  }
  run.metrics = drawingMetrics(run.session, context);
  run.metrics["backend"] = setup.robot->description();
  run.violations = boundViolations(run.metrics, scenario);
  return run;
}

}  // namespace baxter
