// Sweeps without running a drawing: the sweep file's checks, its expansion
// into runs (seeds, grid combinations, random values within bounds), the
// result files, the SQLite table, the rank correlation, the report and the
// trimming of run folders.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "io/text_file.h"
#include "scenario/scenario.h"
#include "sweep/sweep_plan.h"
#include "sweep/sweep_results.h"

namespace baxter {
namespace {

namespace fs = std::filesystem;

const std::string kScenarios = std::string(BAXTER_SOURCE_DIR) + "/scenarios";

std::string errorOf(const std::string& text) {
  try {
    loadSweepText(text, "sweep.yaml", kScenarios);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

const char* const kSweep =
    "name: test\n"
    "scenarios: [default.yaml, thesis/cross_velocity.yaml]\n"
    "seed: 11\n"
    "draws: 3\n"
    "grid:\n"
    "  planning.max_speed: [0.025, 0.05]\n"
    "random:\n"
    "  perturbations.camera_offset_mm[2]: {uniform: [-4, 4]}\n"
    "  perturbations.gravity_model_mass_error: {normal: [0.04, 0.05], min: 0, max: 0.08}\n"
    "  session.final_picture.camera_height_mm: {uniform: [250, 290], integer: true}\n";

TEST(FieldPath, ReadsKeysAndIndices) {
  const ScenarioFieldPath path = parseFieldPath("perturbations.camera_offset_mm[2]");
  ASSERT_EQ(path.steps.size(), 3u);
  EXPECT_EQ(path.steps[0].key, "perturbations");
  EXPECT_EQ(path.steps[1].key, "camera_offset_mm");
  EXPECT_EQ(path.steps[2].index, 2);
  for (const char* bad : {"", "a..b", "a.", "[1]", "a[", "a[x]", "a b", "a.[1]"})
    EXPECT_THROW(parseFieldPath(bad), std::runtime_error) << bad;
}

TEST(FieldPath, SetsAFieldAndTakesAMissingListFromTheDefaults) {
  YAML::Node root = YAML::Load("planning: {max_speed: 0.05}\n");
  const YAML::Node defaults = YAML::Load("perturbations: {camera_offset_mm: [0, 0, 0]}\n");
  setScenarioField(root, parseFieldPath("planning.max_speed"), YAML::Node(0.1), defaults);
  setScenarioField(root, parseFieldPath("controller.type"), YAML::Node("velocity"), defaults);
  setScenarioField(root, parseFieldPath("perturbations.camera_offset_mm[2]"), YAML::Node(3.5), defaults);
  EXPECT_DOUBLE_EQ(root["planning"]["max_speed"].as<double>(), 0.1);
  EXPECT_EQ(root["controller"]["type"].as<std::string>(), "velocity");
  ASSERT_TRUE(root["perturbations"]["camera_offset_mm"].IsSequence());
  EXPECT_EQ(root["perturbations"]["camera_offset_mm"].size(), 3u);
  EXPECT_DOUBLE_EQ(root["perturbations"]["camera_offset_mm"][0].as<double>(), 0.0);
  EXPECT_DOUBLE_EQ(root["perturbations"]["camera_offset_mm"][2].as<double>(), 3.5);
  EXPECT_THROW(setScenarioField(root, parseFieldPath("planning.max_speed.x"), YAML::Node(1), defaults),
               std::runtime_error);
  EXPECT_THROW(
      setScenarioField(root, parseFieldPath("perturbations.camera_offset_mm[3]"), YAML::Node(1), defaults),
      std::runtime_error);
}

TEST(SweepPlan, ExpandsEveryCombinationWithPairedDraws) {
  const SweepPlan plan = loadSweepText(kSweep, "sweep.yaml", kScenarios);
  ASSERT_EQ(plan.groups.size(), 4u);  // 2 bases × 2 speeds
  ASSERT_EQ(plan.runs.size(), 12u);   // × 3 draws
  EXPECT_EQ(plan.groups[0].label, "default, planning.max_speed=0.025");
  EXPECT_EQ(plan.groups[3].label, "cross_velocity, planning.max_speed=0.05");
  std::set<std::string> hashes;
  for (const SweepRun& run : plan.runs) {
    EXPECT_EQ(run.index, &run - plan.runs.data());
    EXPECT_EQ(run.group, run.index / 3);
    EXPECT_EQ(run.draw, run.index % 3);
    // Draw k of every group: the same seed and the same random values.
    const SweepRun& first = plan.runs[static_cast<size_t>(run.draw)];
    EXPECT_EQ(run.seed, first.seed);
    EXPECT_LE(run.seed, 1u << 30);
    ASSERT_EQ(run.values.size(), 4u);
    for (size_t k = 1; k < 4; ++k)
      EXPECT_EQ(yamlValueText(run.values[k].second), yamlValueText(first.values[k].second));
    const double offset = run.values[1].second.as<double>();
    EXPECT_GE(offset, -4.0);
    EXPECT_LE(offset, 4.0);
    const double mass_error = run.values[2].second.as<double>();
    EXPECT_GE(mass_error, 0.0);
    EXPECT_LE(mass_error, 0.08);
    const std::string height = yamlValueText(run.values[3].second);
    EXPECT_EQ(height.find('.'), std::string::npos) << "a whole number: " << height;
    hashes.insert(run.hash);
    // Each run's file is a scenario of its own, with its values and seed.
    const Scenario s = loadScenarioText(run.scenario_yaml, "run.yaml", kScenarios);
    EXPECT_EQ(s.twin.seed, run.seed);
    EXPECT_EQ(s.name, run.base);
    EXPECT_DOUBLE_EQ(s.planning.max_speed, run.group % 2 == 0 ? 0.025 : 0.05);
    EXPECT_DOUBLE_EQ(s.twin.perturbations.camera_offset_mm.z(), offset);
  }
  EXPECT_EQ(hashes.size(), plan.runs.size());
  // The draws differ from each other.
  EXPECT_NE(plan.runs[0].seed, plan.runs[1].seed);
  EXPECT_NE(yamlValueText(plan.runs[0].values[1].second), yamlValueText(plan.runs[1].values[1].second));
}

TEST(SweepPlan, IsTheSameEveryTimeAndChangesWithTheMasterSeed) {
  const SweepPlan a = loadSweepText(kSweep, "sweep.yaml", kScenarios);
  const SweepPlan b = loadSweepText(kSweep, "sweep.yaml", kScenarios);
  std::string other = kSweep;
  other.replace(other.find("seed: 11"), 8, "seed: 12");
  const SweepPlan c = loadSweepText(other, "sweep.yaml", kScenarios);
  for (size_t i = 0; i < a.runs.size(); ++i) {
    EXPECT_EQ(a.runs[i].scenario_yaml, b.runs[i].scenario_yaml);
    EXPECT_NE(a.runs[i].seed, c.runs[i].seed);
  }
  EXPECT_EQ(sweepPlanJson(a), sweepPlanJson(b));
}

TEST(SweepPlan, DrawsFillTheirRange) {
  const SweepPlan plan = loadSweepText(
      "scenarios: default.yaml\ndraws: 400\nrandom:\n  planning.max_speed: {uniform: [0.02, 0.06]}\n"
      "  perturbations.pen_friction: {normal: [0.3, 0.05], min: 0.2, max: 0.4}\n"
      "  perturbations.spring_stiffness_scale: {log_uniform: [0.5, 2]}\n",
      "sweep.yaml", kScenarios);
  double low = 1, high = 0, sum = 0, below_one = 0;
  for (const SweepRun& run : plan.runs) {
    const double v = run.values[0].second.as<double>();
    low = std::min(low, v);
    high = std::max(high, v);
    sum += run.values[1].second.as<double>();
    below_one += run.values[2].second.as<double>() < 1.0;
  }
  EXPECT_LT(low, 0.0215);
  EXPECT_GT(high, 0.0585);
  EXPECT_NEAR(sum / 400, 0.3, 0.01);
  EXPECT_NEAR(below_one / 400, 0.5, 0.1);  // log-uniform: as many below 1 as above
}

TEST(SweepPlan, NamesTheFileTheLineAndTheFieldOfEachProblem) {
  struct Case {
    std::string text, expected;
  };
  const std::vector<Case> cases = {
      {"scenarios: default.yaml\nbogus: 1\n", "sweep.yaml:2: bogus: unknown field"},
      {"seed: 1\n", "scenarios: missing"},
      {"scenarios: nowhere.yaml\n", "sweep.yaml:1: scenarios: "},
      {"scenarios: default.yaml\ndraws: 0\n", "sweep.yaml:2: draws: '0' is not a whole number"},
      {"scenarios: default.yaml\ngrid:\n  controller.type: [impedance, bogus]\n", "controller.type=bogus"},
      {"scenarios: default.yaml\ngrid:\n  planning.no_such_field: [1]\n", "no_such_field"},
      {"scenarios: default.yaml\ngrid:\n  controller.type: impedance\n",
       "sweep.yaml:3: grid axis controller.type: give a list of values"},
      {"scenarios: default.yaml\nrandom:\n  planning.max_speed: {normal: [0.05, 0.01]}\n",
       "sweep.yaml:3: random axis planning.max_speed: a normal distribution needs its bounds"},
      {"scenarios: default.yaml\nrandom:\n  planning.max_speed: {uniform: [0.05, 0.01]}\n",
       "the low end must be below the high end"},
      {"scenarios: default.yaml\nrandom:\n  planning.max_speed: {uniform: [0.01, nan]}\n",
       "not a finite number"},
      {"scenarios: default.yaml\nrandom:\n  planning.max_speed: {uniform: [0.01, 0.05], sigma: 1}\n",
       "sweep.yaml:3: random axis planning.max_speed: unknown key 'sigma'"},
      {"scenarios: default.yaml\nrandom:\n  planning.max_speed: {uniform: [5, 9]}\n", "planning.max_speed="},
      {"scenarios: default.yaml\nrandom:\n  controller.type: {uniform: [0, 1]}\n", "controller.type"},
      {"scenarios: default.yaml\nrandom:\n  a..b: {uniform: [0, 1]}\n", "sweep.yaml:3: random: field 'a..b'"},
      {"scenarios: default.yaml\ngrid:\n  planning.max_speed: [0.02]\nrandom:\n  planning.max_speed: "
       "{uniform: "
       "[0.01, 0.05]}\n",
       "varied twice"},
      {"scenarios: [default.yaml, default.yaml]\n", "a second scenario named default"},
  };
  for (const Case& c : cases) {
    const std::string error = errorOf(c.text);
    EXPECT_NE(error.find(c.expected), std::string::npos) << c.text << "\ngave: " << error;
  }
}

TEST(SweepPlan, TakesInputFilesByTheirPlaceFromTheBase) {
  const fs::path dir = fs::temp_directory_path() / ("sweep_input_" + std::to_string(getpid()));
  fs::create_directories(dir / "elsewhere");
  std::ofstream(dir / "elsewhere" / "image.yaml")
      << "name: image_base\ninput: {kind: svg, path: drawing.svg}\ncontroller: {type: impedance}\n";
  std::ofstream(dir / "elsewhere" / "drawing.svg") << "<svg xmlns='http://www.w3.org/2000/svg' width='50mm' "
                                                      "height='50mm'><path d='M 0 0 L 50 50'/></svg>\n";
  const SweepPlan plan = loadSweepText("scenarios: elsewhere/image.yaml\n", "sweep.yaml", dir.string());
  ASSERT_EQ(plan.runs.size(), 1u);
  const Scenario s =
      loadScenarioText(plan.runs[0].scenario_yaml, "/somewhere/else/run.yaml", "/somewhere/else");
  EXPECT_EQ(fs::path(s.input.path), dir / "elsewhere" / "drawing.svg");
  fs::remove_all(dir);
}

TEST(SweepPlan, EverySweepFileOfTheProjectLoads) {
  int files = 0;
  for (const auto& entry : fs::directory_iterator(kScenarios + "/sweeps")) {
    if (entry.path().extension() != ".yaml") continue;
    const SweepPlan plan = loadSweep(entry.path().string());
    EXPECT_GT(plan.runs.size(), 1u) << entry.path();
    ++files;
  }
  EXPECT_GE(files, 1);
}

TEST(RankCorrelation, IsSpearmansRho) {
  EXPECT_DOUBLE_EQ(rankCorrelation({1, 2, 3, 4}, {10, 20, 30, 1000}), 1.0);
  EXPECT_DOUBLE_EQ(rankCorrelation({1, 2, 3, 4}, {4, 3, 2, 1}), -1.0);
  // Ties take their mean rank: x ranks 1, 2.5, 2.5, 4; y ranks 1, 2, 3, 4.
  EXPECT_NEAR(rankCorrelation({1, 2, 2, 3}, {1, 2, 3, 4}), 0.9486832980505138, 1e-12);
  EXPECT_TRUE(std::isnan(rankCorrelation({1, 2}, {1, 2})));
  EXPECT_TRUE(std::isnan(rankCorrelation({1, 1, 1}, {1, 2, 3})));
  EXPECT_DOUBLE_EQ(rankCorrelation({1, NAN, 2, 3}, {1, 5, 2, 3}), 1.0);
}

TEST(SweepResults, AFailedOrFinishedRunIsNotRunAgainUnlessAsked) {
  SweepRunResult r;
  r.index = 0;
  r.hash = "h";
  EXPECT_TRUE(sweepRunWanted(r, "h", false));  // not run
  r.status = sweep_status::kPassed;
  EXPECT_FALSE(sweepRunWanted(r, "h", false));
  EXPECT_FALSE(sweepRunWanted(r, "h", true));
  EXPECT_TRUE(sweepRunWanted(r, "other", false));  // the scenario changed
  r.status = sweep_status::kError;
  EXPECT_FALSE(sweepRunWanted(r, "h", false));
  EXPECT_TRUE(sweepRunWanted(r, "h", true));
  r.status = sweep_status::kFailedBounds;
  EXPECT_FALSE(sweepRunWanted(r, "h", false));
  EXPECT_TRUE(sweepRunWanted(r, "h", true));
  r.status = sweep_status::kInterrupted;
  EXPECT_TRUE(sweepRunWanted(r, "h", false));
}

class SweepFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("sweep_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(getpid()));
    fs::remove_all(dir_);
    plan_ = loadSweepText(
        "name: folder\nscenarios: default.yaml\ndraws: 4\ngrid:\n  controller.type: [impedance, velocity]\n"
        "random:\n  planning.max_speed: {uniform: [0.02, 0.06]}\n",
        "sweep.yaml", kScenarios);
    fs::create_directories(dir_);
    writeTextFileAtomically((dir_ / "sweep.json").string(), sweepPlanJson(plan_));
    // Runs 0-5 ended (one error, one missed bound), 6 never wrote its file,
    // 7 wrote a file of another scenario.
    for (const SweepRun& run : plan_.runs) {
      fs::create_directories(fs::path(sweepRunFolder(dir_.string(), run.index)) / "out");
      if (run.index >= 6) continue;
      SweepRunResult r;
      r.index = run.index;
      r.hash = run.hash;
      r.host = "host-a";
      r.wall_time_s = 2.0 + run.index;
      r.status = run.index == 1   ? sweep_status::kError
                 : run.index == 4 ? sweep_status::kFailedBounds
                                  : sweep_status::kPassed;
      if (run.index == 1) r.message = "the drawing is out of the right arm's reach";
      if (r.status != sweep_status::kError) {
        // A better score with a slower speed, so that the axis matters.
        const double speed = run.values[1].second.as<double>();
        r.metrics = {{"truth_coverage", 1.0 - speed},
                     {"truth_spurious_ink", 0.0},
                     {"truth_chamfer_mm", 10 * speed},
                     {"pen_force_in_band_fraction_truth", 0.9},
                     {"max_pen_force_n", 5.0 + run.index},
                     {"completed", true},
                     {"seed", 99},
                     {"versions", {{"mujoco", "2.2"}}}};
      }
      writeTextFileAtomically(sweepRunFolder(dir_.string(), run.index) + "/result.json",
                              sweepRunResultJson(r).dump());
    }
    SweepRunResult stale;
    stale.index = 7;
    stale.hash = "0000000000000000";
    stale.status = sweep_status::kPassed;
    writeTextFileAtomically(sweepRunFolder(dir_.string(), 7) + "/result.json",
                            sweepRunResultJson(stale).dump());
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  SweepPlan plan_;
};

TEST_F(SweepFolderTest, CollectsEveryRunWithItsStatus) {
  const SweepCollection c = collectSweep(dir_.string());
  ASSERT_EQ(c.results.size(), 8u);
  EXPECT_EQ(c.results[1].status, sweep_status::kError);
  EXPECT_EQ(c.results[4].status, sweep_status::kFailedBounds);
  EXPECT_EQ(c.results[6].status, sweep_status::kNotRun);
  EXPECT_EQ(c.results[7].status, sweep_status::kNotRun) << "a result of another scenario is not this run's";
  EXPECT_EQ(sweepStatusLine(c), "8 runs: 4 passed, 1 failed bounds, 1 error, 2 not run");
}

TEST_F(SweepFolderTest, WritesOneRowPerRunThatPlainSqlQueries) {
  const SweepCollection c = collectSweep(dir_.string());
  const std::string path = (dir_ / "results.sqlite").string();
  writeSweepDatabase(c, path);
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  auto query = [&](const std::string& sql) {
    std::vector<std::vector<std::string>> rows;
    sqlite3_stmt* s = nullptr;
    EXPECT_EQ(sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr), SQLITE_OK)
        << sql << ": " << sqlite3_errmsg(db);
    while (s && sqlite3_step(s) == SQLITE_ROW) {
      std::vector<std::string> row;
      for (int i = 0; i < sqlite3_column_count(s); ++i) {
        const unsigned char* text = sqlite3_column_text(s, i);
        row.push_back(text ? reinterpret_cast<const char*>(text) : "NULL");
      }
      rows.push_back(row);
    }
    sqlite3_finalize(s);
    return rows;
  };
  EXPECT_EQ(query("SELECT count(*) FROM runs")[0][0], "8");
  const auto by_status = query("SELECT status, count(*) FROM runs GROUP BY status ORDER BY status");
  ASSERT_EQ(by_status.size(), 4u);
  EXPECT_EQ(by_status[0], (std::vector<std::string>{"error", "1"}));
  EXPECT_EQ(by_status[2], (std::vector<std::string>{"not run", "2"}));
  const auto run1 = query("SELECT message, host, score, \"controller.type\" FROM runs WHERE run = 1");
  EXPECT_EQ(run1[0][0], "the drawing is out of the right arm's reach");
  EXPECT_EQ(run1[0][1], "host-a");
  EXPECT_EQ(run1[0][2], "NULL") << "an error has no score";
  EXPECT_EQ(run1[0][3], "impedance");
  // The varied number is a number; a metric named like a fixed column is
  // prefixed; the metrics of a run that drew are there.
  const auto speeds = query(
      "SELECT typeof(\"planning.max_speed\"), metric_seed, max_pen_force_n, completed FROM runs WHERE run = "
      "2");
  EXPECT_EQ(speeds[0], (std::vector<std::string>{"real", "99.0", "7.0", "1.0"}));
  const auto faster = query(
      "SELECT group_label, avg(truth_chamfer_mm) FROM runs WHERE status = 'passed' GROUP BY group_label "
      "ORDER BY group_label");
  ASSERT_EQ(faster.size(), 2u);
  EXPECT_EQ(faster[0][0], "default, controller.type=impedance");
  EXPECT_EQ(query("SELECT kind FROM axes WHERE field = 'planning.max_speed'")[0][0], "random");
  EXPECT_EQ(query("SELECT value FROM sweep WHERE key = 'name'")[0][0], "folder");
  sqlite3_close(db);
  // Written again whole.
  writeSweepDatabase(c, path);
  EXPECT_TRUE(fs::exists(path));
}

TEST_F(SweepFolderTest, ReportsEachGroupAndTheAxisThatMatters) {
  const SweepCollection c = collectSweep(dir_.string());
  EXPECT_EQ(writeSweepReport(c, dir_.string()), "");
  const std::string html = readTextFile((dir_ / "sweep.html").string(), "report");
  EXPECT_NE(html.find("default, controller.type=velocity"), std::string::npos);
  EXPECT_NE(html.find("Which random axis matters"), std::string::npos);
  EXPECT_NE(html.find("<td>planning.max_speed</td>"), std::string::npos);
  EXPECT_NE(html.find("out of the right arm&#39;s reach"), std::string::npos) << "the worst runs with why";
  for (const char* metric : {"score", "truth_chamfer_mm", "max_pen_force_n"}) {
    const fs::path picture = dir_ / ("sweep_" + std::string(metric) + ".png");
    EXPECT_TRUE(fs::exists(picture)) << picture;
    EXPECT_GT(fs::file_size(picture), 1000u);
  }
}

TEST_F(SweepFolderTest, TrimsTheOrdinaryRunsAndKeepsTheFailedAndTheExtremes) {
  for (const SweepRun& run : plan_.runs) {
    const fs::path out = fs::path(sweepRunFolder(dir_.string(), run.index)) / "out";
    std::ofstream(out / "log.csv") << std::string(100000, 'x');
    std::ofstream(out / "drawn.png") << "png";
    std::ofstream(out / "metrics.json") << "{}";
  }
  const SweepCollection c = collectSweep(dir_.string());
  // One best and one worst passed run of each group kept; the failed and
  // the not run ones kept; a budget nothing fits in.
  const int trimmed = trimSweepRuns(c, dir_.string(), 1, 0);
  // Group 0: runs 0, 2, 3 passed (0 and 3 or 2 kept by score), 1 failed.
  // Group 1: runs 5 passed, 4 failed bounds, 6, 7 not run.
  EXPECT_EQ(trimmed, 1);
  int with_log = 0;
  for (const SweepRun& run : plan_.runs) {
    const fs::path out = fs::path(sweepRunFolder(dir_.string(), run.index)) / "out";
    with_log += fs::exists(out / "log.csv");
    EXPECT_TRUE(fs::exists(out / "drawn.png") && fs::exists(out / "metrics.json")) << run.index;
  }
  EXPECT_EQ(with_log, 7);
  EXPECT_TRUE(fs::exists(fs::path(sweepRunFolder(dir_.string(), 1)) / "out" / "log.csv"));
  // A budget everything fits in trims nothing.
  EXPECT_EQ(trimSweepRuns(c, dir_.string(), 0, 1u << 30), 0);
}

}  // namespace
}  // namespace baxter
