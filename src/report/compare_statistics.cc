#include "report/compare_statistics.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "report/drawing_score.h"
#include "report/metric_table.h"

namespace baxter {

void Statistic::add(double v) {
  if (std::isfinite(v)) values.push_back(v);
}

double Statistic::mean() const {
  double s = 0;
  for (double v : values) s += v;
  return values.empty() ? std::nan("") : s / values.size();
}

double Statistic::stddev() const {
  if (values.size() < 2) return 0.0;
  const double m = mean();
  double s = 0;
  for (double v : values) s += (v - m) * (v - m);
  return std::sqrt(s / (values.size() - 1));
}

std::string Statistic::text(int precision) const {
  if (values.empty()) return "n/a";
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(precision);
  out << mean() << " ± " << stddev();
  return out.str();
}

void ScenarioStatistics::addRun(const nlohmann::json& m) {
  for (const MetricInfo* metric : comparedMetrics()) {
    const char* key = metric->name;
    if (m.contains(key) && m[key].is_number()) metrics[key].add(m[key].get<double>());
  }
  score.add(drawingScore(m));
}

const Statistic& ScenarioStatistics::operator[](const std::string& metric) const {
  static const Statistic none;
  const auto found = metrics.find(metric);
  return found == metrics.end() ? none : found->second;
}

namespace {

// Higher mean first; a statistic without values after every one with.
bool scoresBetter(const Statistic& a, const Statistic& b) {
  const double x = a.mean(), y = b.mean();
  if (std::isnan(y)) return !std::isnan(x);
  return !std::isnan(x) && x > y;
}

}  // namespace

std::vector<std::string> rankedByScore(const std::vector<std::string>& names,
                                       const std::map<std::string, ScenarioStatistics>& stats) {
  static const ScenarioStatistics none;
  auto of = [&](const std::string& name) -> const Statistic& {
    const auto found = stats.find(name);
    return (found == stats.end() ? none : found->second).score;
  };
  std::vector<std::string> ranked = names;
  std::stable_sort(ranked.begin(), ranked.end(),
                   [&](const std::string& a, const std::string& b) { return scoresBetter(of(a), of(b)); });
  return ranked;
}

std::vector<ControllerScore> controllersByScore(const std::vector<std::string>& names,
                                                const std::map<std::string, std::string>& controller_of,
                                                const std::map<std::string, ScenarioStatistics>& stats) {
  std::vector<ControllerScore> controllers;
  for (const std::string& name : names) {
    const auto controller = controller_of.find(name);
    const std::string type = controller == controller_of.end() ? std::string() : controller->second;
    auto found = std::find_if(controllers.begin(), controllers.end(),
                              [&](const ControllerScore& c) { return c.controller == type; });
    if (found == controllers.end()) {
      controllers.push_back({type, {}, 0});
      found = controllers.end() - 1;
    }
    ++found->scenarios;
    const auto s = stats.find(name);
    if (s == stats.end()) continue;
    for (double v : s->second.score.values) found->score.add(v);
  }
  std::stable_sort(
      controllers.begin(), controllers.end(),
      [](const ControllerScore& a, const ControllerScore& b) { return scoresBetter(a.score, b.score); });
  return controllers;
}

namespace {

struct ThesisValue {
  const char* drawing;
  const char* controller;
  const char* planned;  // mean ± std as printed, "" when not published
  const char* drawn;
};

// The thesis's Tables 4 and 5 and section 9's figures (match values, lower
// is better).
const ThesisValue kThesis[] = {
    {"rectangle_fast", "velocity", "8.98 ± 9.63", "4.46 ± 0.97"},
    {"rectangle_slow", "velocity", "19.53 ± 19.37", "52.72 ± 68.69"},
    {"circle_fast", "velocity", "24.03 ± 21.27", "47.71 ± 42.24"},
    {"circle_slow", "velocity", "0.98 ± 0.56", "16.19 ± 7.30"},
    {"rectangle_fast", "torque", "56.88 ± 72.62", "15.13 ± 25.61"},
    {"rectangle_slow", "torque", "21.50 ± 12.33", "2.64 ± 3.84"},
    {"circle_fast", "torque", "1.98 ± 1.50", "2.33 ± 2.07"},
    {"circle_slow", "torque", "21.70 ± 21.58", "15.61 ± 22.6"},
    {"smiley", "velocity", "", "15.50"},
    {"smiley", "torque", "", "5.49"},
    {"board", "torque", "", "2.94 ± 2.87"},
    {"cross", "torque", "", "4.52 ± 5.08"},
    {"circle_mark", "torque", "", "2.89 ± 1.18"},
};

}  // namespace

ThesisMatchValues thesisMatchValues(const std::string& drawing, const std::string& controller) {
  ThesisMatchValues values;
  for (const ThesisValue& t : kThesis) {
    if (drawing == t.drawing && controller == t.controller) {
      values.expected_planned = t.planned;
      values.expected_drawn = t.drawn;
    }
  }
  return values;
}

std::string drawingOf(const std::string& name, const std::string& controller) {
  const std::string suffix = "_" + controller;
  return name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0
             ? name.substr(0, name.size() - suffix.size())
             : name;
}

}  // namespace baxter
