// A scenario's bounds held against a drawing's metrics.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace baxter {

// The scenario's bounds that the metrics miss, as text; a metric that is
// missing, NaN or infinite misses its bound, and a drawing whose picture
// cannot be measured misses too.
std::vector<std::string> boundViolations(const nlohmann::json& metrics, const Scenario& scenario);

}  // namespace baxter
