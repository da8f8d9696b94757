// The one-page report of a drawing (report.html).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "report/drawing_metrics.h"

namespace baxter {

// Text made safe inside HTML, in text and in quoted attributes.
std::string htmlEscape(const std::string& text);

// The report: whether the drawing passed (a FAILED heading saying what
// failed and why when it did not), the pictures (file, caption), every
// metric with its meaning from the metric table, the plots (or why there
// are none: plots_missing) and the versions.
std::string reportHtml(const nlohmann::json& metrics, const RunContext& context,
                       const std::string& plots_missing,
                       const std::vector<std::pair<std::string, std::string>>& pictures);

}  // namespace baxter
