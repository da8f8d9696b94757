#include "scenario/scenario.h"

#include <filesystem>
#include <stdexcept>

#include "io/text_file.h"
#include "report/metric_table.h"
#include "scenario/yaml_fields.h"

namespace baxter {

// The one table of metrics says which may be bounded.
const std::vector<std::string>& boundableMetrics() { return boundableMetricNames(); }

namespace {

constexpr double kBig = 1e6;

void bindBounds(YamlSection s, std::vector<MetricBound>& bounds) {
  for (const std::string& metric : boundableMetrics()) {
    if (!s.has(metric)) continue;
    YamlSection b = s.section(metric);
    MetricBound bound;
    bound.metric = metric;
    if (b.has("min")) b.number("min", bound.min, -kBig, kBig);
    if (b.has("max")) b.number("max", bound.max, -kBig, kBig);
    b.finish();
    if (bound.min > bound.max) b.fail("min", "is above max");
    bounds.push_back(bound);
  }
  s.finish();
}

}  // namespace

Scenario loadScenarioText(const std::string& text, const std::string& name_for_errors,
                          const std::string& base_dir) {
  return scenarioFromYaml(loadYamlText(text, name_for_errors), name_for_errors, base_dir);
}

Scenario scenarioFromYaml(const YAML::Node& document, const std::string& name_for_errors,
                          const std::string& base_dir) {
  Scenario scenario;
  scenario.file = name_for_errors;
  scenario.name = std::filesystem::path(name_for_errors).stem().string();
  YamlSection root(document, name_for_errors, "");
  root.text("name", scenario.name);
  root.text("description", scenario.description);
  bindScenarioFields(root, scenario);
  bindBounds(root.section("bounds"), scenario.bounds);
  root.finish();
  scenario.effective = root.effective();

  // The sheet's layout is known to the robot; its pose only to the twin.
  scenario.sheet = scenario.twin.scene.sheet;
  scenario.twin.control_period = scenario.control_period;
  scenario.twin.initial_pose = scenario.initial_pose;
  DrawingInput& in = scenario.input;
  if (in.kind != StrokeInputKind::kShape && !std::filesystem::path(in.path).is_absolute())
    in.path = (std::filesystem::path(base_dir.empty() ? "." : base_dir) / in.path).string();
  return scenario;
}

Scenario loadScenario(const std::string& path) {
  return loadScenarioText(readTextFile(path, "scenario"), path,
                          std::filesystem::path(path).parent_path().string());
}

std::string effectiveScenarioText(const Scenario& scenario) {
  YAML::Emitter out;
  out << YAML::Comment("The effective scenario: " + scenario.file + " with every default filled in.");
  out << scenario.effective;
  return std::string(out.c_str()) + "\n";
}

}  // namespace baxter
