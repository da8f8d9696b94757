// What a drawing leaves behind: pictures, the log, plots, metrics.json and a
// one-page report, written into a result folder (io/result_folder.h). The
// parts: the metrics (report/drawing_metrics.h, report/metric_table.h), the
// bounds (report/metric_bounds.h), the log (report/run_log.h), the plots
// (report/plot_script.h) and the page (report/report_html.h).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "report/drawing_metrics.h"
#include "report/metric_bounds.h"
#include "report/report_html.h"
#include "session/drawing_session.h"

namespace baxter {

// Writes expected.png, planned.png, drawn.png, camera_before.png,
// camera_after.png, strokes.svg, log.csv, the plots (gnuplot, started
// without a shell), metrics.json, scenario.yaml and report.html into folder
// (an existing folder, the partial folder of a ResultFolder); a stop asked
// for while writing is noted in metrics.json. Throws naming the file that
// cannot be written.
void writeRunOutputs(const std::string& folder, const SessionResult& result, nlohmann::json metrics,
                     const RunContext& context);

}  // namespace baxter
