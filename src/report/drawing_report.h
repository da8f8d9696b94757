// What a drawing leaves behind: pictures, the log, plots, metrics.json and a
// one-page report, written into a folder so that a half-written folder is
// never left looking like a result.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>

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
};

// Text made safe inside HTML.
std::string htmlEscape(const std::string& text);

// The numbers of metrics.json.
nlohmann::json drawingMetrics(const SessionResult& result, const RunContext& context);

// Whether every bound of the scenario holds; the failures as text.
std::vector<std::string> boundViolations(const nlohmann::json& metrics, const Scenario& scenario);

// Writes expected.png, planned.png, drawn.png, camera_before.png,
// camera_after.png, strokes.svg, log.csv, the plots, metrics.json,
// scenario.yaml and report.html into directory (created, or replaced with
// the old one kept as directory.previous). Throws naming the folder when it
// cannot be written.
void writeRunOutputs(const std::string& directory, const SessionResult& result, const nlohmann::json& metrics,
                     const RunContext& context);

// A fresh, empty folder beside directory (directory.partial-PID) to write
// results into; throws naming directory when it cannot be made.
std::string startResultFolder(const std::string& directory);

// Puts a complete partial folder in place as directory; an earlier result
// is kept as directory.previous. Throws naming directory on failure.
void finishResultFolder(const std::string& partial, const std::string& directory);

}  // namespace baxter
