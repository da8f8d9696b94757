// The one table of what metrics.json holds: each metric's name, unit and
// meaning, whether only a simulation can measure it, whether a scenario may
// bound it and whether compare aggregates it. metrics.json, the report, the
// bounds check, the scenario loader and compare all read it.
#pragma once

#include <string>
#include <vector>

namespace baxter {

// Which way a metric is better, where it has a way.
enum class Better { kNeither, kLower, kHigher };

// One entry of metrics.json.
struct MetricInfo {
  const char* name;
  const char* unit;  // SI or mm, deg, px; "" for fractions, flags and text
  const char* meaning;
  // Only a simulation's ground truth gives it (absent on the robot, and a
  // bound on it then does not apply).
  bool needs_truth = false;
  // A scenario's bounds may name it.
  bool boundable = false;
  // Measured on the final picture of the drawing: null when there is none.
  bool from_drawn_picture = false;
  // A value that is there but not finite fails the drawing even unbounded.
  bool must_be_measurable = false;
  // compare aggregates it (mean and std in compare.csv); compare_heading is
  // its column in compare.md ("" for compare.csv only), shown with
  // compare_precision decimals.
  bool compared = false;
  const char* compare_heading = "";
  int compare_precision = 2;
  Better better = Better::kNeither;
};

// Every metric, in the order compare's columns and the scenario's bounds
// take them.
const std::vector<MetricInfo>& metricTable();

// The entry of a metric, or null when the table has none of that name.
const MetricInfo* findMetric(const std::string& name);

// The names of the metrics a scenario may bound, in the table's order.
const std::vector<std::string>& boundableMetricNames();

// The metrics compare aggregates, in the table's order.
std::vector<const MetricInfo*> comparedMetrics();

// "mm", "lower is better", as one short text for people ("" when neither
// says anything).
std::string metricNote(const MetricInfo& metric);

}  // namespace baxter
