#include "sweep/sweep_plan.h"

#include <nlohmann/json.hpp>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>

#include "io/text_file.h"
#include "io/yaml_text.h"
#include "scenario/scenario.h"

namespace baxter {

namespace fs = std::filesystem;

namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// FNV-1a of text, continued from h.
std::uint64_t fnv1a(const std::string& text, std::uint64_t h = 0xcbf29ce484222325ull) {
  for (const unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

// A generator of this file's own, so that a run's random values are the
// same with every standard library: splitmix64 in sequence.
class RunRandom {
 public:
  explicit RunRandom(std::uint64_t seed) : state_(seed) {}
  // Uniform in [0, 1).
  double uniform() {
    state_ = splitmix64(state_);
    return static_cast<double>(state_ >> 11) * 0x1.0p-53;
  }
  double normal() {  // Box-Muller
    const double u = 1.0 - uniform(), v = uniform();
    return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * M_PI * v);
  }

 private:
  std::uint64_t state_;
};

std::string at(const std::string& file, const YAML::Node& node) {
  return file + ":" + std::to_string(node.Mark().line + 1);
}

double finiteNumber(const YAML::Node& node, const std::string& where, const std::string& what) {
  double value = NAN;
  if (node.IsScalar()) {
    try {
      value = node.as<double>();
    } catch (const YAML::Exception&) {
    }
  }
  if (!std::isfinite(value))
    throw std::runtime_error(where + ": " + what + ": '" + yamlValueText(node) + "' is not a finite number");
  return value;
}

double drawValue(const RandomAxis& axis, RunRandom& random) {
  double value = 0.0;
  switch (axis.distribution) {
    case Distribution::kUniform:
      value = axis.a + (axis.b - axis.a) * random.uniform();
      break;
    case Distribution::kLogUniform:
      value = std::exp(std::log(axis.a) + (std::log(axis.b) - std::log(axis.a)) * random.uniform());
      break;
    case Distribution::kNormal:
      // Redrawn until within the bounds; the bounds hold the mean (checked),
      // so this ends fast for any sane standard deviation, and is clamped
      // after a thousand tries.
      for (int tries = 0; tries < 1000; ++tries) {
        value = axis.a + axis.b * random.normal();
        if (value >= axis.min && value <= axis.max) break;
      }
      break;
  }
  if (axis.integer) value = std::round(value);
  return std::min(axis.max, std::max(axis.min, value));
}

YAML::Node numberNode(double value, bool integer) {
  if (integer) return YAML::Node(static_cast<long long>(value));
  char text[40];
  std::snprintf(text, sizeof text, "%.9g", value);
  return YAML::Node(std::string(text));
}

RandomAxis randomAxis(const std::string& file, const std::string& field, const YAML::Node& spec) {
  RandomAxis axis;
  axis.field = parseFieldPath(field);
  axis.line = spec.Mark().line + 1;
  const std::string where = at(file, spec) + ": random axis " + field;
  if (!spec.IsMap())
    throw std::runtime_error(where +
                             ": give a distribution, e.g. {uniform: [-5, 5]} or "
                             "{normal: [0, 2], min: -5, max: 5}");
  int distributions = 0;
  bool have_min = false, have_max = false;
  for (const auto& entry : spec) {
    const std::string key = entry.first.as<std::string>();
    const YAML::Node& value = entry.second;
    if (key == "uniform" || key == "normal" || key == "log_uniform") {
      ++distributions;
      axis.distribution = key == "uniform"  ? Distribution::kUniform
                          : key == "normal" ? Distribution::kNormal
                                            : Distribution::kLogUniform;
      if (!value.IsSequence() || value.size() != 2)
        throw std::runtime_error(where + ": " + key + ": give two numbers, " +
                                 (key == "normal" ? "[mean, standard deviation]" : "[low, high]"));
      axis.a = finiteNumber(value[0], where, key);
      axis.b = finiteNumber(value[1], where, key);
    } else if (key == "min") {
      axis.min = finiteNumber(value, where, key);
      have_min = true;
    } else if (key == "max") {
      axis.max = finiteNumber(value, where, key);
      have_max = true;
    } else if (key == "integer") {
      try {
        axis.integer = value.as<bool>();
      } catch (const YAML::Exception&) {
        throw std::runtime_error(where + ": integer: '" + yamlValueText(value) + "' is not true or false");
      }
    } else {
      throw std::runtime_error(at(file, entry.first) + ": random axis " + field + ": unknown key '" + key +
                               "' (uniform, normal, log_uniform, min, max, integer)");
    }
  }
  if (distributions != 1)
    throw std::runtime_error(where + ": give exactly one of uniform, normal, log_uniform");
  if (axis.distribution == Distribution::kNormal) {
    if (!have_min || !have_max)
      throw std::runtime_error(where + ": a normal distribution needs its bounds, min and max");
    if (!(axis.b > 0)) throw std::runtime_error(where + ": normal: the standard deviation must be above 0");
    if (!(axis.min <= axis.a && axis.a <= axis.max))
      throw std::runtime_error(where + ": normal: the mean must lie within [min, max]");
  } else {
    if (!(axis.a < axis.b)) throw std::runtime_error(where + ": the low end must be below the high end");
    if (axis.distribution == Distribution::kLogUniform && !(axis.a > 0))
      throw std::runtime_error(where + ": log_uniform: both ends must be above 0");
    if (have_min || have_max)
      throw std::runtime_error(where + ": min and max are for a normal distribution; " +
                               "a uniform one is bounded by its own ends");
    axis.min = axis.a;
    axis.max = axis.b;
  }
  if (axis.integer && std::ceil(axis.min) > std::floor(axis.max))
    throw std::runtime_error(where + ": no whole number lies within the bounds");
  return axis;
}

}  // namespace

ScenarioFieldPath parseFieldPath(const std::string& text) {
  ScenarioFieldPath path;
  path.text = text;
  size_t i = 0;
  auto fail = [&](const std::string& why) {
    throw std::runtime_error("field '" + text + "': " + why +
                             " (give map keys joined by '.', a list element as [index], e.g. "
                             "perturbations.camera_offset_mm[2])");
  };
  bool after_dot = false;  // a key must follow a '.'
  while (i < text.size()) {
    if (text[i] == '[' && !after_dot) {
      const size_t close = text.find(']', i);
      if (close == std::string::npos || close == i + 1) fail("an index without its closing ']'");
      int index = 0;
      for (size_t k = i + 1; k < close; ++k) {
        if (!std::isdigit(static_cast<unsigned char>(text[k])) || index > 100000) fail("a bad index");
        index = index * 10 + (text[k] - '0');
      }
      if (path.steps.empty()) fail("an index before any key");
      path.steps.push_back({"", index});
      i = close + 1;
      after_dot = i < text.size() && text[i] == '.';
      if (after_dot) {
        ++i;
        if (i == text.size()) fail("a '.' at its end");
      } else if (i < text.size() && text[i] != '[') {
        fail("'" + std::string(1, text[i]) + "' after an index");
      }
      continue;
    }
    size_t end = i;
    while (end < text.size() && text[end] != '.' && text[end] != '[') {
      const unsigned char c = static_cast<unsigned char>(text[end]);
      if (!std::isalnum(c) && c != '_') fail("'" + std::string(1, text[end]) + "' in a key");
      ++end;
    }
    if (end == i) fail("an empty key");
    path.steps.push_back({text.substr(i, end - i), -1});
    i = end;
    after_dot = false;
    if (i < text.size() && text[i] == '.') {
      after_dot = true;
      ++i;
      if (i == text.size()) fail("a '.' at its end");
    }
  }
  if (path.steps.empty()) fail("empty");
  return path;
}

void setScenarioField(YAML::Node& root, const ScenarioFieldPath& path, const YAML::Node& value,
                      const YAML::Node& defaults) {
  // yaml-cpp's nodes are references: walking with operator[] on a copy
  // changes the tree.
  YAML::Node node = root;
  for (size_t i = 0; i < path.steps.size(); ++i) {
    const ScenarioFieldPath::Step& step = path.steps[i];
    const bool last = i + 1 == path.steps.size();
    // A list the file does not give is the scenario's default, whole, with
    // one element changed.
    if (i + 1 < path.steps.size() && path.steps[i + 1].index >= 0 && step.index < 0 && node.IsMap() &&
        !node[step.key].IsDefined()) {
      YAML::Node fallback = defaults;
      for (size_t k = 0; k <= i && fallback.IsDefined(); ++k) {
        const ScenarioFieldPath::Step& s = path.steps[k];
        const YAML::Node next = s.index >= 0
                                    ? (fallback.IsSequence() && static_cast<size_t>(s.index) < fallback.size()
                                           ? fallback[static_cast<size_t>(s.index)]
                                           : YAML::Node())
                                    : (fallback.IsMap() ? fallback[s.key] : YAML::Node());
        fallback.reset(next);
      }
      if (fallback.IsDefined() && fallback.IsSequence()) node[step.key] = YAML::Clone(fallback);
    }
    if (step.index >= 0) {
      if (!node.IsSequence() || static_cast<size_t>(step.index) >= node.size())
        throw std::runtime_error("field '" + path.text + "': the scenario has no list element [" +
                                 std::to_string(step.index) + "] there");
      if (last) {
        node[static_cast<size_t>(step.index)] = value;
        return;
      }
      YAML::Node next = node[static_cast<size_t>(step.index)];
      node.reset(next);
      continue;
    }
    if (node.IsDefined() && !node.IsNull() && !node.IsMap())
      throw std::runtime_error("field '" + path.text + "': '" + step.key +
                               "' is inside a value, not a section");
    if (last) {
      node[step.key] = value;
      return;
    }
    YAML::Node next = node[step.key];
    if (!next.IsDefined() || next.IsNull()) {
      node[step.key] = YAML::Node(YAML::NodeType::Map);
      next = node[step.key];
    }
    node.reset(next);
  }
}

std::string yamlValueText(const YAML::Node& value) {
  if (value.IsScalar()) return value.Scalar();
  YAML::Emitter out;
  out.SetMapFormat(YAML::Flow);
  out.SetSeqFormat(YAML::Flow);
  out << value;
  return out.c_str();
}

std::uint64_t drawSeed(std::uint64_t master_seed, int draw) {
  return splitmix64(splitmix64(master_seed) + static_cast<std::uint64_t>(draw)) % ((1ull << 30) + 1);
}

namespace {

// FNV-1a over a YAML tree: each scalar, key and nesting marked, without
// emitting the text (yaml-cpp's emitter costs about 2 ms a scenario).
void hashNode(const YAML::Node& node, std::uint64_t& h) {
  auto feed = [&h](const std::string& text, char mark) { h = fnv1a(std::string(1, mark), fnv1a(text, h)); };
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      feed(node.Scalar(), 's');
      break;
    case YAML::NodeType::Sequence:
      feed("", '[');
      for (const YAML::Node& item : node) hashNode(item, h);
      feed("", ']');
      break;
    case YAML::NodeType::Map:
      feed("", '{');
      for (const auto& entry : node) {
        feed(entry.first.Scalar(), 'k');
        hashNode(entry.second, h);
      }
      feed("", '}');
      break;
    default:
      feed("", '~');
  }
}

}  // namespace

std::string scenarioHash(const Scenario& scenario) {
  std::uint64_t h = fnv1a("");
  hashNode(scenario.effective, h);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

SweepPlan loadSweep(const std::string& path) {
  return loadSweepText(readTextFile(path, "sweep"), path, fs::path(path).parent_path().string());
}

SweepPlan loadSweepText(const std::string& text, const std::string& name_for_errors,
                        const std::string& base_dir) {
  const YAML::Node document = loadYamlText(text, name_for_errors);
  const std::string& file = name_for_errors;
  if (!document.IsMap())
    throw std::runtime_error(file + ": a sweep file is a map of fields (name, scenarios, ...)");
  SweepPlan plan;
  plan.file = file;
  plan.name = fs::path(file).stem().string();
  const fs::path base(base_dir.empty() ? "." : base_dir);
  std::vector<YAML::Node> scenario_nodes;
  for (const auto& entry : document) {
    const std::string key = entry.first.as<std::string>();
    const YAML::Node& value = entry.second;
    const std::string where = at(file, entry.first) + ": " + key;
    if (key == "name" || key == "description") {
      if (!value.IsScalar()) throw std::runtime_error(where + ": give a text");
      (key == "name" ? plan.name : plan.description) = value.Scalar();
    } else if (key == "scenarios") {
      if (value.IsScalar()) {
        scenario_nodes.push_back(value);
      } else if (value.IsSequence() && value.size() > 0) {
        for (const YAML::Node& item : value) {
          if (!item.IsScalar()) throw std::runtime_error(at(file, item) + ": scenarios: give file names");
          scenario_nodes.push_back(item);
        }
      } else {
        throw std::runtime_error(where + ": give a scenario file or a list of them");
      }
    } else if (key == "seed") {
      const double seed = finiteNumber(value, where, "the master seed");
      if (seed < 0 || seed > 1e15 || seed != std::floor(seed))
        throw std::runtime_error(where + ": '" + yamlValueText(value) +
                                 "' is not a whole number in [0, 1e15]");
      plan.seed = static_cast<std::uint64_t>(seed);
    } else if (key == "draws") {
      const double draws = finiteNumber(value, where, "the draws per group");
      if (draws < 1 || draws > kMaxSweepRuns || draws != std::floor(draws))
        throw std::runtime_error(where + ": '" + yamlValueText(value) + "' is not a whole number in [1, " +
                                 std::to_string(kMaxSweepRuns) + "]");
      plan.draws = static_cast<int>(draws);
    } else if (key == "seeds") {
      if (!value.IsScalar() || (value.Scalar() != "derived" && value.Scalar() != "scenario"))
        throw std::runtime_error(where + ": '" + yamlValueText(value) +
                                 "' is not derived (from the master seed) or scenario (the scenario's seed + "
                                 "the draw)");
      plan.seeds_from_scenario = value.Scalar() == "scenario";
    } else if (key == "grid") {
      if (!value.IsMap() || value.size() == 0)
        throw std::runtime_error(where + ": give fields, each with its list of values");
      for (const auto& axis_entry : value) {
        GridAxis axis;
        const std::string field = axis_entry.first.as<std::string>();
        const std::string axis_where = at(file, axis_entry.first) + ": grid axis " + field;
        try {
          axis.field = parseFieldPath(field);
        } catch (const std::exception& e) {
          throw std::runtime_error(at(file, axis_entry.first) + ": grid: " + e.what());
        }
        axis.line = axis_entry.first.Mark().line + 1;
        if (!axis_entry.second.IsSequence() || axis_entry.second.size() == 0)
          throw std::runtime_error(axis_where + ": give a list of values, e.g. [impedance, velocity]");
        for (const YAML::Node& v : axis_entry.second) axis.values.push_back(YAML::Clone(v));
        plan.grid.push_back(std::move(axis));
      }
    } else if (key == "random") {
      if (!value.IsMap() || value.size() == 0)
        throw std::runtime_error(where + ": give fields, each with its distribution");
      for (const auto& axis_entry : value) {
        const std::string field = axis_entry.first.as<std::string>();
        try {
          plan.random.push_back(randomAxis(file, field, axis_entry.second));
        } catch (const std::runtime_error& e) {
          const std::string message = e.what();
          if (message.rfind("field '", 0) == 0)
            throw std::runtime_error(at(file, axis_entry.first) + ": random: " + message);
          throw;
        }
      }
    } else {
      throw std::runtime_error(where +
                               ": unknown field (name, description, scenarios, seed, draws, grid, random)");
    }
  }
  if (scenario_nodes.empty())
    throw std::runtime_error(file + ": scenarios: missing (the base scenario files)");
  std::set<std::string> fields;
  for (const GridAxis& axis : plan.grid) fields.insert(axis.field.text);
  for (const RandomAxis& axis : plan.random) {
    if (!fields.insert(axis.field.text).second)
      throw std::runtime_error(file + ":" + std::to_string(axis.line) + ": random axis " + axis.field.text +
                               ": the field is varied twice");
  }
  for (const std::string& field : fields) {
    if (field == "name")
      throw std::runtime_error(file +
                               ": a sweep does not vary the scenario's name (its runs are grouped by it)");
  }

  // The bases: each file read and checked as `run` reads it.
  struct Base {
    YAML::Node node, effective;
    std::string name, dir;
    std::uint64_t seed = 0;
  };
  std::vector<Base> bases;
  std::set<std::string> base_names;
  for (const YAML::Node& item : scenario_nodes) {
    fs::path scenario_path(item.Scalar());
    if (scenario_path.is_relative()) scenario_path = base / scenario_path;
    std::error_code error;
    const fs::path absolute = fs::absolute(scenario_path, error).lexically_normal();
    Base b;
    try {
      b.node = loadYamlFile(absolute.string(), "scenario");
      b.dir = absolute.parent_path().string();
      Scenario s = scenarioFromYaml(b.node, absolute.string(), b.dir);
      b.name = s.name;
      b.effective = s.effective;
      b.seed = s.twin.seed;
      // Input files by their absolute path: the run's file lives elsewhere.
      if (s.input.kind != StrokeInputKind::kShape)
        b.node["input"]["path"] = fs::absolute(s.input.path).string();
      b.node["name"] = s.name;
    } catch (const std::exception& e) {
      throw std::runtime_error(at(file, item) + ": scenarios: " + e.what());
    }
    if (!base_names.insert(b.name).second)
      throw std::runtime_error(at(file, item) + ": scenarios: a second scenario named " + b.name);
    plan.scenarios.push_back(absolute.string());
    bases.push_back(std::move(b));
  }

  // Every combination of grid values, the first axis slowest.
  size_t combinations = 1;
  for (const GridAxis& axis : plan.grid) {
    combinations *= axis.values.size();
    if (combinations * bases.size() * static_cast<size_t>(plan.draws) > kMaxSweepRuns)
      throw std::runtime_error(file + ": more than " + std::to_string(kMaxSweepRuns) + " runs");
  }
  const size_t total = combinations * bases.size() * static_cast<size_t>(plan.draws);
  if (total > kMaxSweepRuns)
    throw std::runtime_error(file + ": more than " + std::to_string(kMaxSweepRuns) + " runs");
  const bool seed_varied = fields.count("seed") > 0;
  int group_index = 0;
  for (const Base& b : bases) {
    for (size_t combination = 0; combination < combinations; ++combination, ++group_index) {
      SweepGroup group;
      group.base = b.name;
      group.label = b.name;
      std::vector<std::pair<const GridAxis*, const YAML::Node*>> chosen;
      size_t rest = combination;
      std::vector<size_t> picks(plan.grid.size());
      for (size_t i = plan.grid.size(); i-- > 0;) {
        picks[i] = rest % plan.grid[i].values.size();
        rest /= plan.grid[i].values.size();
      }
      for (size_t i = 0; i < plan.grid.size(); ++i) {
        const std::string text = yamlValueText(plan.grid[i].values[picks[i]]);
        group.grid.emplace_back(plan.grid[i].field.text, text);
        group.label += ", " + plan.grid[i].field.text + "=" + text;
      }
      for (int draw = 0; draw < plan.draws; ++draw) {
        SweepRun run;
        run.index = static_cast<int>(plan.runs.size());
        run.group = group_index;
        run.draw = draw;
        run.base = b.name;
        run.seed =
            plan.seeds_from_scenario ? b.seed + static_cast<std::uint64_t>(draw) : drawSeed(plan.seed, draw);
        if (run.seed > (1u << 30))
          throw std::runtime_error(file + ": " + b.name + ": its seed + " + std::to_string(draw) +
                                   " is above a scenario's largest seed, 2^30");
        YAML::Node node = YAML::Clone(b.node);
        node["seed"] = run.seed;
        auto set = [&](const std::string& field_text, const ScenarioFieldPath& field, const YAML::Node& value,
                       int line, const char* kind) {
          try {
            setScenarioField(node, field, value, b.effective);
          } catch (const std::exception& e) {
            throw std::runtime_error(file + ":" + std::to_string(line) + ": " + kind + " " + field_text +
                                     ": " + b.name + ": " + e.what());
          }
          run.values.emplace_back(field_text, YAML::Clone(value));
        };
        for (size_t i = 0; i < plan.grid.size(); ++i)
          set(plan.grid[i].field.text, plan.grid[i].field, plan.grid[i].values[picks[i]], plan.grid[i].line,
              "grid axis");
        for (const RandomAxis& axis : plan.random) {
          RunRandom random(splitmix64(run.seed ^ fnv1a(axis.field.text)) ^ plan.seed);
          set(axis.field.text, axis.field, numberNode(drawValue(axis, random), axis.integer), axis.line,
              "random axis");
        }
        if (seed_varied) {
          for (const auto& [field, value] : run.values) {
            if (field == "seed") run.seed = value.as<std::uint64_t>(0);
          }
        }
        // Checked as `run` will read it. A value a scenario refuses is
        // named by the axis that set it.
        Scenario checked;
        try {
          checked = scenarioFromYaml(node, b.name + " (run " + std::to_string(run.index) + ")", b.dir);
        } catch (const std::exception& e) {
          std::string axes;
          for (const auto& [field, value] : run.values)
            axes += (axes.empty() ? "" : ", ") + field + "=" + yamlValueText(value);
          throw std::runtime_error(file + ": run " + std::to_string(run.index) + " of " + b.name +
                                   (axes.empty() ? "" : " (" + axes + ")") + ": " + e.what());
        }
        YAML::Emitter out;
        out << YAML::Comment("Run " + std::to_string(run.index) + " of the sweep " + plan.name + " (" + file +
                             "): " + group.label + ", draw " + std::to_string(draw) +
                             ". `baxter-draw run` on this file reproduces it.");
        out << node;
        run.scenario_yaml = std::string(out.c_str()) + "\n";
        run.hash = scenarioHash(checked);
        plan.runs.push_back(std::move(run));
      }
      plan.groups.push_back(std::move(group));
    }
  }
  return plan;
}

std::string sweepPlanJson(const SweepPlan& plan) {
  nlohmann::json j;
  j["name"] = plan.name;
  j["description"] = plan.description;
  j["file"] = plan.file;
  j["seed"] = plan.seed;
  j["seeds"] = plan.seeds_from_scenario ? "scenario" : "derived";
  j["draws"] = plan.draws;
  j["scenarios"] = plan.scenarios;
  nlohmann::json grid = nlohmann::json::array(), random = nlohmann::json::array();
  for (const GridAxis& axis : plan.grid) grid.push_back(axis.field.text);
  for (const RandomAxis& axis : plan.random) random.push_back(axis.field.text);
  j["grid_axes"] = grid;
  j["random_axes"] = random;
  nlohmann::json groups = nlohmann::json::array();
  for (const SweepGroup& g : plan.groups) {
    nlohmann::json group;
    group["label"] = g.label;
    group["base"] = g.base;
    for (const auto& [field, value] : g.grid) group["grid"][field] = value;
    groups.push_back(group);
  }
  j["groups"] = groups;
  nlohmann::json runs = nlohmann::json::array();
  for (const SweepRun& r : plan.runs) {
    nlohmann::json run;
    run["index"] = r.index;
    run["group"] = r.group;
    run["draw"] = r.draw;
    run["seed"] = r.seed;
    run["base"] = r.base;
    run["hash"] = r.hash;
    for (const auto& [field, value] : r.values) run["values"][field] = yamlValueText(value);
    runs.push_back(run);
  }
  j["runs"] = runs;
  return j.dump(1) + "\n";
}

}  // namespace baxter
