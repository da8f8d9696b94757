#include "report/metric_bounds.h"

#include <cmath>
#include <sstream>

#include "report/metric_table.h"

namespace baxter {

std::vector<std::string> boundViolations(const nlohmann::json& metrics, const Scenario& scenario) {
  std::vector<std::string> violations;
  for (const MetricBound& bound : scenario.bounds) {
    // Only a simulation knows the true sheet: on the robot these bounds do
    // not apply.
    const MetricInfo* info = findMetric(bound.metric);
    const bool needs_truth = info && info->needs_truth;
    if (needs_truth && !metrics.contains(bound.metric)) continue;
    if (!metrics.contains(bound.metric) || !metrics[bound.metric].is_number()) {
      violations.push_back(bound.metric + " is not available");
      continue;
    }
    const double value = metrics[bound.metric].get<double>();
    std::ostringstream text;
    // Written so that NaN fails: a value that cannot be judged misses its bound.
    if (!std::isfinite(value))
      text << bound.metric << " could not be measured (" << value << ")";
    else if (!(value >= bound.min))
      text << bound.metric << " = " << value << " is below its bound " << bound.min;
    else if (!(value <= bound.max))
      text << bound.metric << " = " << value << " is above its bound " << bound.max;
    if (!text.str().empty()) violations.push_back(text.str());
  }
  // A drawing whose picture exists but cannot be judged is no pass either.
  for (const MetricInfo& metric : metricTable()) {
    if (!metric.must_be_measurable) continue;
    const char* key = metric.name;
    if (metrics.contains(key) && metrics[key].is_number() && !std::isfinite(metrics[key].get<double>()))
      violations.push_back(std::string(key) + " could not be measured from the final picture");
  }
  // A blank drawing fails whatever the scenario's bounds: in each view that
  // was judged, the ink's centre line is shorter than kBlankInkShare of the
  // expected one.
  const double expected = metrics.value("expected_length_mm", 0.0);
  for (const char* key : {"ink_length_mm", "truth_ink_length_mm"}) {
    if (expected > 0 && metrics.contains(key) && metrics[key].is_number() &&
        !(metrics[key].get<double>() >= kBlankInkShare * expected)) {
      std::ostringstream text;
      text << "the drawing is blank: " << key << " = " << metrics[key].get<double>() << " mm, less than "
           << kBlankInkShare * 100 << " % of the expected " << expected << " mm";
      violations.push_back(text.str());
    }
  }
  return violations;
}

}  // namespace baxter
