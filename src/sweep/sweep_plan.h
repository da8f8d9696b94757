// A sweep: many seeded, perturbed drawings of one or more base scenarios.
// A sweep file names the bases, grid axes (every listed value of a scenario
// field, all combinations) and random axes (a numeric field drawn from a
// distribution within bounds), the number of draws per combination and a
// master seed. Expanded, it is a list of runs, each a whole scenario file of
// its own whose seed is derived from the master seed, so that any run can
// be reproduced alone with `baxter-draw run` on that file.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <vector>

namespace baxter {

// A field of a scenario as a sweep names it: map keys joined by '.', a list
// element by its index in brackets ("perturbations.camera_offset_mm[2]").
struct ScenarioFieldPath {
  std::string text;
  struct Step {
    std::string key;  // a map's key, or empty for a list index
    int index = -1;
  };
  std::vector<Step> steps;
};

// Parses "a.b[2].c"; throws a one-line reason when it is not such a path.
ScenarioFieldPath parseFieldPath(const std::string& text);

// Sets the field in a scenario's YAML tree, making the maps on the way; a
// list the tree does not hold is taken whole from defaults (the effective
// scenario) and its element set. Throws naming the path.
void setScenarioField(YAML::Node& root, const ScenarioFieldPath& path, const YAML::Node& value,
                      const YAML::Node& defaults = YAML::Node());

enum class Distribution { kUniform, kNormal, kLogUniform };

struct GridAxis {
  ScenarioFieldPath field;
  std::vector<YAML::Node> values;
  int line = 0;  // in the sweep file
};

struct RandomAxis {
  ScenarioFieldPath field;
  Distribution distribution = Distribution::kUniform;
  // uniform and log-uniform: [a, b]; normal: mean a, standard deviation b,
  // redrawn until within [min, max].
  double a = 0.0, b = 0.0;
  double min = 0.0, max = 0.0;
  bool integer = false;  // rounded to the nearest whole number
  int line = 0;
};

// One run of a sweep.
struct SweepRun {
  int index = 0;           // 0 .. runs - 1, the Slurm array task's id
  int group = 0;           // its base scenario and grid combination
  int draw = 0;            // 0 .. draws - 1 within the group
  std::uint64_t seed = 0;  // the run's seed (the scenario's seed field)
  std::string base;        // the base scenario's name
  // The varied fields' values as written into the scenario: the grid's,
  // then the random axes'.
  std::vector<std::pair<std::string, YAML::Node>> values;
  std::string scenario_yaml;  // the run's whole scenario file
  std::string hash;           // of its effective scenario (scenarioHash)
};

// A group of runs: one base scenario with one combination of grid values.
struct SweepGroup {
  std::string label;  // "default, controller.type=velocity"
  std::string base;
  std::vector<std::pair<std::string, std::string>> grid;  // field, value as text
};

struct SweepPlan {
  std::string name;
  std::string description;
  std::string file;  // the sweep file
  std::uint64_t seed = 0;
  // Draw k's seed: derived from the master seed (drawSeed), or the base
  // scenario's own seed + k (`seeds: scenario`, as compare seeds its runs).
  bool seeds_from_scenario = false;
  int draws = 1;
  std::vector<std::string> scenarios;  // the bases' files, absolute
  std::vector<GridAxis> grid;
  std::vector<RandomAxis> random;
  std::vector<SweepGroup> groups;
  std::vector<SweepRun> runs;  // groups × draws, group by group
};

// The largest sweep a file may describe.
constexpr int kMaxSweepRuns = 1000000;

// Reads, checks and expands a sweep file: every run's scenario is loaded as
// `run` would load it, so that a field or value a scenario refuses is an
// error here, naming the sweep file, its line and the field, before any
// run starts. Throws std::runtime_error with one line.
SweepPlan loadSweep(const std::string& path);

// The same from text (tests); relative scenario paths from base_dir.
SweepPlan loadSweepText(const std::string& text, const std::string& name_for_errors,
                        const std::string& base_dir);

// The seed of draw k of a sweep with that master seed: every group's draw k
// has the same seed and the same random values (paired comparisons), and
// the seed lies in a scenario's seed range [0, 2^30].
std::uint64_t drawSeed(std::uint64_t master_seed, int draw);

// What identifies a run's scenario: the hash of its effective scenario
// (every field with its value, defaults filled in), so that a run done
// with other defaults is not taken for done.
struct Scenario;
std::string scenarioHash(const Scenario& scenario);

// The plan as JSON (sweep.json in a sweep's folder): what the tasks, the
// status and the collect steps read.
std::string sweepPlanJson(const SweepPlan& plan);

// A field's value as one line of text ("0.05", "velocity", "[0, 1, 2]").
std::string yamlValueText(const YAML::Node& value);

}  // namespace baxter
