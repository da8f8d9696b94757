#include "report/compare_statistics.h"

#include <cmath>
#include <sstream>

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
}

const Statistic& ScenarioStatistics::operator[](const std::string& metric) const {
  static const Statistic none;
  const auto found = metrics.find(metric);
  return found == metrics.end() ? none : found->second;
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
