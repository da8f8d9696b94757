// The numbers of metrics.json: what a drawing session gave, measured
// against the expected drawing and, in the twin, the ground truth. Every
// key is in the metric table (report/metric_table.h).
#pragma once

#include <Eigen/Geometry>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "control/force_band.h"
#include "scenario/scenario.h"
#include "session/drawing_session.h"

namespace baxter {

// What the report needs beside the session's own result.
struct RunContext {
  const Scenario* scenario = nullptr;
  std::string effective_scenario;               // YAML text
  std::string strokes_svg;                      // the planned strokes as SVG
  std::map<std::string, std::string> versions;  // library -> version
  double wall_time_s = 0.0;
  // Files made during the run that belong in the folder (name there ->
  // where it is now): moved in with the rest.
  std::map<std::string, std::string> extra_files;
  // Ground truth, when the backend is the twin.
  bool have_truth = false;
  Eigen::Isometry3d true_rMo = Eigen::Isometry3d::Identity();
  // The band the pen force is judged against when there is no scenario (a
  // game's drawings); with a scenario, penForceBand of its controller.
  ForceBand pen_force_band;
  // N: the pressing force that stops the drawing (SafetyConfig's
  // pen_force_limit) when there is no scenario; with a scenario, its
  // controller's.
  double pen_force_limit = SafetyConfig().pen_force_limit;
};

// The numbers of metrics.json.
nlohmann::json drawingMetrics(const SessionResult& result, const RunContext& context);

}  // namespace baxter
