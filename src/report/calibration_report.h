// What a rig calibration (baxter-draw calibrate, run --calibrate) writes:
// the calibration file, its figures, the views it found the mount from and
// the marks it drew, each where the camera found it.
#pragma once

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>

#include "backend/simulation_truth.h"
#include "session/calibration_run.h"

namespace baxter {

// The marks' front view (the picture after they were drawn) in colour:
// each mark's place as a blue cross, the circle found as a green one and
// its centre, a mark not found as a red square of its search.
cv::Mat calibrationMarksPicture(const RigCalibrationRun& run, const RigCalibrationConfig& config);
// The views' pictures with the dots found, four to a row.
cv::Mat calibrationViewsPicture(const RigCalibrationRun& run);

// The calibration's figures (addCalibrationMetrics, with the twin's truth
// when there is one), whether it calibrated and why not, its robot time,
// each view's and each mark's.
nlohmann::json calibrationFigures(const RigCalibrationRun& run, const SimulationTruth* truth);

// Writes calibration.yaml (when it calibrated), calibration.json (the
// figures), calibration_marks.png and calibration_views.png into folder;
// names every file written.
std::vector<std::string> writeCalibrationFiles(const std::string& folder, const RigCalibrationRun& run,
                                               const RigCalibrationConfig& config,
                                               const nlohmann::json& figures);

}  // namespace baxter
