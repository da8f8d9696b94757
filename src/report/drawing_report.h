// What a drawing leaves behind: pictures, the log, plots, metrics.json and a
// one-page report, written into a result folder (io/result_folder.h).
#pragma once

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
};

// Text made safe inside HTML, in text and in quoted attributes.
std::string htmlEscape(const std::string& text);

// The numbers of metrics.json.
nlohmann::json drawingMetrics(const SessionResult& result, const RunContext& context);

// The scenario's bounds that the metrics miss, as text; a metric that is
// missing, NaN or infinite misses its bound, and a drawing whose picture
// cannot be measured misses too.
std::vector<std::string> boundViolations(const nlohmann::json& metrics, const Scenario& scenario);

// Writes expected.png, planned.png, drawn.png, camera_before.png,
// camera_after.png, strokes.svg, log.csv, the plots (gnuplot, started
// without a shell), metrics.json, scenario.yaml and report.html into folder
// (an existing folder, the partial folder of a ResultFolder); a stop asked
// for while writing is noted in metrics.json. Throws naming the file that
// cannot be written.
void writeRunOutputs(const std::string& folder, const SessionResult& result, nlohmann::json metrics,
                     const RunContext& context);

}  // namespace baxter
