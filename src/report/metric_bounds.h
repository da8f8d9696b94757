// A scenario's bounds held against a drawing's metrics.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace baxter {

// A drawing whose ink (camera or true) has a centre line shorter than this
// share of the expected one is blank.
constexpr double kBlankInkShare = 0.05;

// The scenario's bounds that the metrics miss, as text; a metric that is
// missing, NaN or infinite misses its bound, a drawing whose picture cannot
// be measured misses too, and so does a blank drawing (kBlankInkShare),
// bounds or none.
std::vector<std::string> boundViolations(const nlohmann::json& metrics, const Scenario& scenario);

}  // namespace baxter
