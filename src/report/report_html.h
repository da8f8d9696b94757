// The one-page report of a drawing (report.html).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "report/drawing_metrics.h"

namespace baxter {

// Text made safe inside HTML, in text and in quoted attributes.
std::string htmlEscape(const std::string& text);

// The report: the pictures, every metric with its meaning from the metric
// table, the plots (or why there are none: plots_missing) and the versions.
std::string reportHtml(const nlohmann::json& metrics, const RunContext& context,
                       const std::string& plots_missing);

}  // namespace baxter
