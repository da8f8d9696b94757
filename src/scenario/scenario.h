// A scenario: one drawing to make, with everything that shapes it (the
// input and its size, the planning, the controller and its gains, the
// scene and its perturbations, the seed) and the metric bounds a regression
// run must meet. Loaded from YAML with every field checked.
#pragma once

#include <yaml-cpp/yaml.h>
#include <array>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "backend/twin_config.h"
#include "control/controller_config.h"
#include "planning/shapes.h"
#include "planning/stroke_extraction.h"
#include "planning/stroke_plan.h"
#include "planning/stroke_timing.h"
#include "session/final_picture.h"
#include "session/rig_calibration.h"
#include "session/sheet_estimate_choice.h"
#include "session/sheet_search.h"
#include "session/sheet_tracking.h"
#include "session/stroke_completion.h"

namespace baxter {

// What to draw.
struct DrawingInput {
  StrokeInputKind kind = StrokeInputKind::kShape;
  ShapeKind shape = ShapeKind::kSmiley;
  std::string path;                           // image or SVG file, relative to the scenario file
  double width_mm = 300.0;                    // rectangle, board
  double height_mm = 150.0;                   // rectangle
  double diameter_mm = 100.0;                 // circle, circle mark, cross
  double size_mm = 200.0;                     // images, SVGs and the smiley: fitted into this width
  double mm_per_px = 0.0;                     // images: the thesis's r; 0 to fit size_mm instead
  std::array<double, 2> centre_mm{0.0, 0.0};  // centre on the sheet (sheet frame)
  // Images: how lines are found (planning/stroke_extraction.h).
  int threshold = 70;  // grey level below which a pixel is line
  StrokeTracing tracing = StrokeTracing::kSkeletonGraph;
  double spur_length_px = 0.0;  // 0: twice the measured line width
  double speck_length_px = 2.0;
  double junction_merge_px = 0.0;  // 0: twice the measured line width
  double simplify_tolerance_px = 0.5;
  double svg_tolerance = 5e-5;  // m, SVGs: flattening of curves on the sheet

  // Every field, for scenarios (see scenario/yaml_fields.h for the archive).
  template <class Archive>
  void serialize(Archive& a) {
    a.choice("kind", kind, kInputKindNames);
    a.choice("shape", shape, kShapeNames);
    a.text("path", path);
    a.number("width_mm", width_mm, 1, 1000);
    a.number("height_mm", height_mm, 1, 1000);
    a.number("diameter_mm", diameter_mm, 1, 1000);
    a.number("size_mm", size_mm, 1, 1000);
    a.number("mm_per_px", mm_per_px, 0, 100);
    a.numbers("centre_mm", centre_mm, -500, 500);
    a.integer("threshold", threshold, 1, 254);
    a.choice("tracing", tracing, kTracingNames);
    a.number("spur_length_px", spur_length_px, 0, 1000);
    a.number("speck_length_px", speck_length_px, 0, 1000);
    a.number("junction_merge_px", junction_merge_px, 0, 1000);
    a.number("simplify_tolerance_px", simplify_tolerance_px, 0, 100);
    a.scaled("svg_tolerance_mm", svg_tolerance, 1000.0, 0.001, 10);
    a.check(kind == StrokeInputKind::kShape || !path.empty(), "path", "an image or SVG input needs a path");
  }

  static constexpr std::pair<StrokeInputKind, const char*> kInputKindNames[] = {
      {StrokeInputKind::kShape, "shape"}, {StrokeInputKind::kImage, "image"}, {StrokeInputKind::kSvg, "svg"}};
  static constexpr std::pair<ShapeKind, const char*> kShapeNames[] = {
      {ShapeKind::kRectangle, "rectangle"}, {ShapeKind::kCircle, "circle"},
      {ShapeKind::kSmiley, "smiley"},       {ShapeKind::kBoard, "board"},
      {ShapeKind::kCross, "cross"},         {ShapeKind::kCircleMark, "circle_mark"}};
  static constexpr std::pair<StrokeTracing, const char*> kTracingNames[] = {
      {StrokeTracing::kSkeletonGraph, "skeleton_graph"}, {StrokeTracing::kThesisContours, "thesis_contours"}};
};

// How strokes become a timed pen motion (planning/stroke_timing.h).
struct PlanningConfig {
  double max_speed = 0.05;        // m/s along the strokes
  double max_acceleration = 0.5;  // m/s^2
  double hover_height = 0.05;     // m above the paper between strokes
  double travel_speed = 0.10;     // m/s of pen-up moves
  TimingMethod timing =
      TimingMethod::kSpeedProfile;  // smooth (bounded acceleration, slower corners) or thesis
  StrokeOrdering order = StrokeOrdering::kAutomatic;  // auto (optimise images and SVGs), optimise, keep
  double corner_deviation = 2.5e-4;                   // m
  double landing_height = 0.01;                       // m, at most hover_height
  double landing_speed = 0.02;                        // m/s
  double travel_corner_deviation = 0.01;              // m
  double max_step = 0.001;                            // m between samples
  // Between strokes the pen waits above the next stroke's first point, at
  // the hover and the landing height, until it has stayed within
  // settle_distance of its target (and slower than 1 cm/s) for 0.1 s, at
  // most settle_timeout (session/drawing_session.h). 0: never waits.
  double settle_distance = 0.01;  // m
  double settle_timeout = 2.0;    // s
  // Each stroke's first point is held until the controller's pressing force
  // estimate has reached the force band's lower edge for landing_dwell, at
  // most landing_timeout (session/drawing_session.h). 0: never waits.
  double landing_dwell = 0.02;   // s
  double landing_timeout = 1.0;  // s

  template <class Archive>
  void serialize(Archive& a) {
    a.number("max_speed", max_speed, 0.001, 1.0);
    a.number("max_acceleration", max_acceleration, 0.01, 20.0);
    a.number("hover_height", hover_height, 0.005, 0.3);
    a.number("travel_speed", travel_speed, 0.001, 1.0);
    a.choice("timing", timing, kTimingNames);
    a.choice("order", order, kOrderNames);
    a.number("corner_deviation", corner_deviation, 1e-6, 0.01);
    a.number("landing_height", landing_height, 0, 0.3);
    a.number("landing_speed", landing_speed, 0.001, 0.5);
    a.number("travel_corner_deviation", travel_corner_deviation, 0, 0.1);
    a.number("max_step", max_step, 1e-5, 0.01);
    a.number("settle_distance", settle_distance, 0, 0.1);
    a.number("settle_timeout", settle_timeout, 0, 30);
    a.number("landing_dwell", landing_dwell, 0, 1);
    a.number("landing_timeout", landing_timeout, 0, 30);
  }

  static constexpr std::pair<TimingMethod, const char*> kTimingNames[] = {
      {TimingMethod::kSpeedProfile, "smooth"}, {TimingMethod::kThesisConstantSpeed, "thesis"}};
  static constexpr std::pair<StrokeOrdering, const char*> kOrderNames[] = {
      {StrokeOrdering::kAutomatic, "auto"},
      {StrokeOrdering::kShortestTravel, "optimise"},
      {StrokeOrdering::kAsGiven, "keep"}};
};

// What the robot's program is given for a drawing: the input, the planning,
// the controller, the sheet as it knows it (its size and dots: the sheet's
// pose is what the camera measures) and the session's pose and tick. Runs on
// the robot use only this.
struct DrawingSetup {
  DrawingInput input;
  PlanningConfig planning;
  ControllerConfig controller;
  SheetConfig sheet;
  std::string initial_pose = "drawing_ready";  // from models/poses.yaml
  double control_period = 0.002;               // s, the control tick (500 Hz)
  FinalPictureConfig final_picture;            // the picture that judges the drawing
  SheetSearchConfig sheet_search;              // where else the camera looks for the dots
  SheetEstimateChoice sheet_estimate;          // camera, touch, both or given
  CompletionConfig completion;                 // the missing stretches drawn again after the drawing
  SheetTrackingConfig sheet_tracking;          // the sheet followed between strokes
  RigCalibrationConfig calibration;            // how calibrate (and run --calibrate) calibrate the rig

  // The session's own fields (the scenario's "session" section).
  template <class Archive>
  void serializeSession(Archive& a) {
    a.text("initial_pose", initial_pose);
    a.number("control_period", control_period, 0.001, 0.02);
    a.object("final_picture", final_picture);
    a.object("sheet_search", sheet_search);
    a.object("sheet_estimate", sheet_estimate);
    a.object("completion", completion);
    a.object("sheet_tracking", sheet_tracking);
    a.object("calibration", calibration);
  }
};

// One bound on a metric of metrics.json.
struct MetricBound {
  std::string metric;
  double min = -1e300;
  double max = 1e300;
};

// A scenario: the set-up the robot's program gets, and what only the
// simulation has.
struct Scenario : DrawingSetup {
  std::string file;  // where it was read from
  std::string name;
  std::string description;
  // Only the simulation's: the true scene (the sheet's pose), the twin's
  // physics, its perturbations and the seed. A run on the robot ignores it.
  TwinConfig twin;
  std::vector<MetricBound> bounds;
  YAML::Node effective;  // every field with its effective value
};

// Every field of a scenario but its name, description and bounds, in the
// file's layout: the set-up (input, planning, controller, session) and what
// only the twin has (seed, scene, perturbations, twin). loadScenario binds
// them with a YamlSection; tests walk them with archives of their own.
template <class Archive>
void bindScenarioFields(Archive& root, Scenario& scenario) {
  root.object("input", scenario.input);
  root.object("planning", scenario.planning);
  root.object("controller", scenario.controller);
  root.group("session", [&](auto& session) { scenario.serializeSession(session); });
  bindTwin(root, scenario.twin);
}

// Reads and checks a scenario file; throws std::runtime_error naming the
// file, the line, the field and the value of the first problem.
Scenario loadScenario(const std::string& path);

// A scenario held in memory (a bag's copy, a fuzzer's input): name_for_errors
// stands for the file in messages and names the scenario by default;
// relative input paths are taken from base_dir. Throws as loadScenario.
Scenario loadScenarioText(const std::string& text, const std::string& name_for_errors,
                          const std::string& base_dir);

// The same from a document already parsed (a sweep's runs, made in memory).
Scenario scenarioFromYaml(const YAML::Node& document, const std::string& name_for_errors,
                          const std::string& base_dir);

// The effective scenario as YAML text, every default filled in.
std::string effectiveScenarioText(const Scenario& scenario);

// The names metrics.json holds that bounds may name.
const std::vector<std::string>& boundableMetrics();

}  // namespace baxter
