// compare's figures: each scenario's metrics over its runs (mean ± std),
// and the thesis's published match values to put beside them.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace baxter {

// One metric over the runs that measured it (non-finite values left out).
struct Statistic {
  std::vector<double> values;
  void add(double v);
  double mean() const;    // NaN without values
  double stddev() const;  // sample standard deviation, 0 below two values
  // "mean ± std" with precision decimals, "n/a" without values.
  std::string text(int precision = 2) const;
};

// Each compared metric (report/metric_table.h) of one scenario's runs.
struct ScenarioStatistics {
  std::map<std::string, Statistic> metrics;
  // Adds the compared numbers of one run's metrics.json.
  void addRun(const nlohmann::json& run_metrics);
  // The metric's statistic (empty when no run measured it).
  const Statistic& operator[](const std::string& metric) const;
};

// The thesis's match values (Tables 4 and 5, section 9) of a drawing with
// a controller, as printed ("mean ± std"); "" where it gives none.
struct ThesisMatchValues {
  std::string expected_planned;
  std::string expected_drawn;
};
ThesisMatchValues thesisMatchValues(const std::string& drawing, const std::string& controller);

// The drawing a scenario draws: its name without the controller's suffix
// ("circle_fast_velocity" with "velocity" is "circle_fast").
std::string drawingOf(const std::string& scenario_name, const std::string& controller);

}  // namespace baxter
