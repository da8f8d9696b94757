// compare's figures: each scenario's metrics over its runs (mean ± std),
// its runs' scores (report/drawing_score.h) and the ranking by them, and the
// thesis's published match values to put beside them.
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
  // drawingScore of each run, in the order added.
  Statistic score;
  // Adds the compared numbers and the score of one run's metrics.json.
  void addRun(const nlohmann::json& run_metrics);
  // The metric's statistic (empty when no run measured it).
  const Statistic& operator[](const std::string& metric) const;
};

// The scenarios, best first by their runs' mean score (those without a
// scored run last), the order given kept between equal scores.
std::vector<std::string> rankedByScore(const std::vector<std::string>& names,
                                       const std::map<std::string, ScenarioStatistics>& stats);

// One controller's score over every run of every scenario it drew.
struct ControllerScore {
  std::string controller;
  Statistic score;
  int scenarios = 0;
};

// The controllers of the scenarios (scenario name -> controller name), best
// first by their mean score over all their runs, as rankedByScore.
std::vector<ControllerScore> controllersByScore(const std::vector<std::string>& names,
                                                const std::map<std::string, std::string>& controller_of,
                                                const std::map<std::string, ScenarioStatistics>& stats);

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
