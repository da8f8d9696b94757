// What a drawing leaves behind: pictures, the log, plots, metrics.json and a
// one-page report, written into a result folder (io/result_folder.h). The
// parts: the metrics (report/drawing_metrics.h, report/metric_table.h), the
// bounds (report/metric_bounds.h), the log (report/run_log.h), the plots
// (report/plot_script.h) and the page (report/report_html.h).
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>

#include "report/drawing_metrics.h"
#include "report/metric_bounds.h"
#include "report/report_html.h"
#include "session/drawing_session.h"

namespace baxter {

// The dot search's view: the sheet estimate's last hand camera picture
// (stretched to the full grey range when too dark to see) with the four
// dots found marked and numbered in their order (green), or, when the
// search did not find them (found false), every dot-like blob it found
// (red), under a line saying which. Empty when there is no picture.
cv::Mat dotSearchPicture(const SheetEstimate& sheet, bool found);
// The places of a sheet search side by side: each one's last picture with
// what was found in it, named by the camera's move.
cv::Mat sheetSearchPicture(const std::vector<SheetSearchPlace>& places);

// Writes the pictures that exist (expected.png, planned.png, drawn.png,
// drawn_front_view.png, camera_before.png, camera_after.png,
// dot_search.png), strokes.svg, scenario.yaml, log.csv, the plots (gnuplot,
// started without a shell; none when nothing was drawn), report.html, the
// context's extra files and, last, metrics.json into folder (an existing
// folder, the partial folder of a ResultFolder). stamp, when given, is
// called on the metrics just before report.html and again just before
// metrics.json, for figures that must cover the writing (the wall time). A
// stop asked for while writing is noted in metrics.json. Returns the
// metrics as metrics.json has them. Throws naming the file that cannot be
// written.
nlohmann::json writeRunOutputs(const std::string& folder, const SessionResult& result, nlohmann::json metrics,
                               const RunContext& context,
                               const std::function<void(nlohmann::json&)>& stamp = {});

}  // namespace baxter
