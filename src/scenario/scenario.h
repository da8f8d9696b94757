// A scenario: one drawing to make, with everything that shapes it (the
// input and its size, the planning, the controller and its gains, the
// scene and its perturbations, the seed) and the metric bounds a regression
// run must meet. Loaded from YAML with every field checked.
#pragma once

#include <yaml-cpp/yaml.h>
#include <array>
#include <map>
#include <string>
#include <vector>

#include "backend/twin_config.h"
#include "control/controller_config.h"

namespace baxter {

// What to draw.
struct DrawingInput {
  std::string kind = "shape";                 // shape, image or svg
  std::string shape = "smiley";               // rectangle, circle, smiley, board, cross, circle_mark
  std::string path;                           // image or SVG file, relative to the scenario file
  double width_mm = 300.0;                    // rectangle, board
  double height_mm = 150.0;                   // rectangle, board
  double diameter_mm = 100.0;                 // circle, circle mark, cross
  double size_mm = 200.0;                     // images, SVGs and the smiley: fitted into this width
  double mm_per_px = 0.0;                     // images: the thesis's r; 0 to fit size_mm instead
  std::array<double, 2> centre_mm{0.0, 0.0};  // centre on the sheet (sheet frame)
  int threshold = 70;                         // images: grey level below which a pixel is line
};

// How strokes become a timed pen motion.
struct PlanningConfig {
  double max_speed = 0.05;        // m/s along the strokes
  double max_acceleration = 0.5;  // m/s^2
  double hover_height = 0.05;     // m above the paper between strokes
  double travel_speed = 0.10;     // m/s of pen-up moves
  std::string timing = "smooth";  // smooth (bounded acceleration, slower corners) or thesis
  std::string order = "auto";     // auto (optimise images and SVGs), optimise, keep
};

// One bound on a metric of metrics.json.
struct MetricBound {
  std::string metric;
  double min = -1e300;
  double max = 1e300;
};

struct Scenario {
  std::string file;  // where it was read from
  std::string name;
  std::string description;
  DrawingInput input;
  PlanningConfig planning;
  ControllerConfig controller;
  TwinConfig twin;  // the scene, its perturbations and the seed
  std::vector<MetricBound> bounds;
  YAML::Node effective;  // every field with its effective value
};

// Reads and checks a scenario file; throws std::runtime_error naming the
// file, the line, the field and the value of the first problem.
Scenario loadScenario(const std::string& path);

// A scenario held in memory (a bag's copy, a fuzzer's input): name_for_errors
// stands for the file in messages and names the scenario by default;
// relative input paths are taken from base_dir. Throws as loadScenario.
Scenario loadScenarioText(const std::string& text, const std::string& name_for_errors,
                          const std::string& base_dir);

// The effective scenario as YAML text, every default filled in.
std::string effectiveScenarioText(const Scenario& scenario);

// The names metrics.json holds that bounds may name.
const std::vector<std::string>& boundableMetrics();

}  // namespace baxter
