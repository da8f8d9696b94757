// Scenario files: every field checked, errors that name the file, the line,
// the field and the value, and an effective scenario that reads back the same.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "io/yaml_text.h"
#include "model/joint_poses.h"
#include "model/model_files.h"
#include "scenario/scenario.h"

namespace baxter {
namespace {

std::string writeScenario(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name + ".yaml";
  std::ofstream(path) << text;
  return path;
}

std::string errorOf(const std::string& path) {
  try {
    loadScenario(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(Scenario, AnUnknownKeyIsNamedWithItsLine) {
  const std::string path = writeScenario("unknown", "name: x\ncontroller:\n  type: velocity\n  gian: 3\n");
  const std::string error = errorOf(path);
  EXPECT_NE(error.find(path + ":4: controller.gian: unknown field"), std::string::npos) << error;
}

TEST(Scenario, AWrongTypeIsNamedWithTheValue) {
  const std::string path = writeScenario("type", "planning:\n  max_speed: fast\n");
  const std::string error = errorOf(path);
  EXPECT_NE(error.find(path + ":2: planning.max_speed: 'fast' is not a number"), std::string::npos) << error;
}

TEST(Scenario, AnOutOfRangeValueIsNamedWithTheRange) {
  const std::string path = writeScenario("range", "scene:\n  sheet:\n    yaw_deg: 80\n");
  const std::string error = errorOf(path);
  EXPECT_NE(error.find(path + ":3: scene.sheet.yaw_deg: 80 is out of range [-45, 45]"), std::string::npos)
      << error;
}

TEST(Scenario, AnUnknownChoiceListsTheAcceptedOnes) {
  const std::string path = writeScenario("choice", "controller:\n  type: magic\n");
  const std::string error = errorOf(path);
  EXPECT_NE(error.find("controller.type: 'magic' is not one of position, velocity, torque, impedance"),
            std::string::npos)
      << error;
}

TEST(Scenario, AListOfTheWrongLengthIsRejected) {
  const std::string path = writeScenario("list", "controller:\n  torque:\n    stiffness: [1, 2, 3]\n");
  EXPECT_NE(errorOf(path).find("controller.torque.stiffness: a list is not a list of 7 numbers"),
            std::string::npos)
      << errorOf(path);
}

TEST(Scenario, AMissingFileAndBrokenYamlAreNamed) {
  EXPECT_NE(errorOf("/nonexistent/scenario.yaml").find("/nonexistent/scenario.yaml: no such scenario file"),
            std::string::npos);
  const std::string path = writeScenario("broken", "input: [unclosed\n");
  EXPECT_NE(errorOf(path).find(path + ":"), std::string::npos);
  EXPECT_NE(errorOf(path).find("not valid YAML"), std::string::npos) << errorOf(path);
}

TEST(Scenario, AnUnknownMetricBoundIsRejected) {
  const std::string path = writeScenario("bound", "bounds:\n  chamfer_mm: {max: 1.5}\n  beauty: {min: 1}\n");
  EXPECT_NE(errorOf(path).find("bounds.beauty: unknown field"), std::string::npos) << errorOf(path);
}

TEST(Scenario, TheEffectiveScenarioHasEveryDefaultAndReadsBackTheSame) {
  const std::string path =
      writeScenario("effective", "name: e\ninput: {kind: shape, shape: circle, diameter_mm: 120}\nseed: 7\n");
  const Scenario scenario = loadScenario(path);
  EXPECT_EQ(scenario.input.shape, ShapeKind::kCircle);
  EXPECT_DOUBLE_EQ(scenario.input.diameter_mm, 120);
  EXPECT_EQ(scenario.twin.seed, 7u);
  const std::string text = effectiveScenarioText(scenario);
  for (const char* field : {"max_speed", "contact_force_min", "pen_friction", "yaw_deg", "stiffness"}) {
    EXPECT_NE(text.find(field), std::string::npos) << field << " missing from\n" << text;
  }
  const std::string again = writeScenario("effective_again", text);
  const Scenario reread = loadScenario(again);
  const std::string reread_text = effectiveScenarioText(reread);
  // The first line names the file it came from; the rest must be the same.
  EXPECT_EQ(reread_text.substr(reread_text.find('\n')), text.substr(text.find('\n')));
}

TEST(Scenario, AnEmptyOrCommentsOnlyFileIsRefused) {
  // An empty file must not quietly run the default drawing.
  for (const char* text : {"", "# only a comment\n\n# and another\n", "~\n"}) {
    const std::string path = writeScenario("empty", text);
    const std::string error = errorOf(path);
    EXPECT_NE(error.find(path + ":1: has no fields"), std::string::npos) << "'" << text << "': " << error;
  }
}

TEST(Scenario, ASecondDocumentIsRefusedWithItsLine) {
  const std::string path = writeScenario("two_documents", "name: a\nseed: 1\n---\nname: b\n");
  const std::string error = errorOf(path);
  EXPECT_NE(error.find(path + ":3: a second YAML document"), std::string::npos) << error;
  const std::string empty_second = writeScenario("two_documents_empty", "name: a\n---\n# nothing\n");
  EXPECT_NE(errorOf(empty_second).find(empty_second + ":2: a second YAML document"), std::string::npos)
      << errorOf(empty_second);
}

TEST(Scenario, ADuplicateKeyIsRefusedWithBothLines) {
  const std::string top = writeScenario("duplicate_top", "name: a\nseed: 1\nname: b\n");
  EXPECT_NE(errorOf(top).find(top + ":3: name: duplicate key, first at line 1"), std::string::npos)
      << errorOf(top);
  const std::string deep = writeScenario(
      "duplicate_deep", "controller:\n  ik:\n    damping: 0.1\n    position_gain: 2\n    damping: 0.2\n");
  EXPECT_NE(errorOf(deep).find(deep + ":5: controller.ik.damping: duplicate key, first at line 3"),
            std::string::npos)
      << errorOf(deep);
  // In a flow map and in a map inside a list too.
  const std::string flow = writeScenario("duplicate_flow", "bounds:\n  coverage: {min: 0.5, min: 0.9}\n");
  EXPECT_NE(errorOf(flow).find("bounds.coverage.min: duplicate key, first at line 2"), std::string::npos)
      << errorOf(flow);
  const std::string listed = writeScenario("duplicate_listed", "notes:\n  - {a: 1, a: 2}\n");
  EXPECT_NE(errorOf(listed).find("notes[0].a: duplicate key"), std::string::npos) << errorOf(listed);
}

TEST(Scenario, NotANumberAndInfinityAreRefused) {
  const std::string nan = writeScenario("nan", "planning:\n  max_speed: .nan\n");
  EXPECT_NE(errorOf(nan).find(nan + ":2: planning.max_speed: '.nan' is not a finite number"),
            std::string::npos)
      << errorOf(nan);
  const std::string inf = writeScenario("inf", "bounds:\n  chamfer_mm: {max: .inf}\n");
  EXPECT_NE(errorOf(inf).find(inf + ":2: bounds.chamfer_mm.max: '.inf' is not a finite number"),
            std::string::npos)
      << errorOf(inf);
  const std::string listed = writeScenario("inf_list", "input:\n  centre_mm: [0, -.Inf]\n");
  EXPECT_NE(errorOf(listed).find("input.centre_mm: item 2, '-.Inf', is not a finite number"),
            std::string::npos)
      << errorOf(listed);
  const std::string whole = writeScenario("nan_seed", "seed: .NaN\n");
  EXPECT_NE(errorOf(whole).find(whole + ":1: seed: '.NaN' is not a whole number"), std::string::npos)
      << errorOf(whole);
}

TEST(Scenario, AnAliasCannotMakeAnEndlessOrAHugeTree) {
  const std::string self = writeScenario("self_alias", "notes: &x [*x]\n");
  EXPECT_NE(errorOf(self).find(self + ":1: nested deeper than 64 levels"), std::string::npos)
      << errorOf(self);
  std::string laughs = "a0: &a0 [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]\n";
  for (int i = 1; i < 8; ++i) {
    laughs += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int j = 0; j < 10; ++j) laughs += (j ? ", *a" : "*a") + std::to_string(i - 1);
    laughs += "]\n";
  }
  const std::string huge = writeScenario("laughs", laughs);
  EXPECT_NE(errorOf(huge).find("more than 1000000 values (aliases expanded)"), std::string::npos)
      << errorOf(huge);
}

TEST(Scenario, AScenarioIsReadFromTextAsFromAFile) {
  const std::string text = "description: from memory\ninput: {kind: svg, path: drawing.svg}\nseed: 5\n";
  const Scenario scenario = loadScenarioText(text, "bag:/run.bag/scenario.yaml", "/some/folder");
  EXPECT_EQ(scenario.file, "bag:/run.bag/scenario.yaml");
  EXPECT_EQ(scenario.name, "scenario");
  EXPECT_EQ(scenario.description, "from memory");
  EXPECT_EQ(scenario.input.path, "/some/folder/drawing.svg");
  EXPECT_EQ(scenario.twin.seed, 5u);
  try {
    loadScenarioText("seed: 1\nplanning:\n  max_speed: -1\n", "memory.yaml", ".");
    FAIL() << "no error for a value out of range";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("memory.yaml:3: planning.max_speed: -1 is out of range"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(loadScenarioText("", "memory.yaml", "."), std::runtime_error);
}

TEST(Scenario, AFolderIsNotAScenario) {
  EXPECT_NE(errorOf(::testing::TempDir()).find("is a folder"), std::string::npos)
      << errorOf(::testing::TempDir());
}

std::string posesErrorOf(const std::string& text) {
  const std::string path = writeScenario("poses", text);
  try {
    JointPoses::load(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(JointPosesFile, IsAsStrictAsAScenario) {
  const std::string arm = "[0, 0, 0, 0, 0, 0, 0]";
  EXPECT_NE(posesErrorOf("").find("has no fields"), std::string::npos) << posesErrorOf("");
  const std::string twice = "ready:\n  left: " + arm + "\n  right: " + arm + "\n  left: " + arm + "\n";
  EXPECT_NE(posesErrorOf(twice).find(":4: ready.left: duplicate key, first at line 2"), std::string::npos)
      << posesErrorOf(twice);
  const std::string nan = "ready:\n  left: [0, 0, .nan, 0, 0, 0, 0]\n  right: " + arm + "\n";
  EXPECT_NE(posesErrorOf(nan).find("ready.left[2]: '.nan' is not a finite number"), std::string::npos)
      << posesErrorOf(nan);
  const std::string two = "ready:\n  left: " + arm + "\n  right: " + arm + "\n---\nother: {}\n";
  EXPECT_NE(posesErrorOf(two).find(":4: a second YAML document"), std::string::npos) << posesErrorOf(two);
}

TEST(Scenario, EveryScenarioOfTheProjectLoads) {
  const std::filesystem::path root = std::filesystem::path(modelsDirectory()).parent_path() / "scenarios";
  int count = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    // sweeps/ holds sweep files, not scenarios (tests/sweep_test.cc loads them).
    if (entry.path().extension() != ".yaml" || entry.path().parent_path().filename() == "sweeps") continue;
    EXPECT_NO_THROW(loadScenario(entry.path().string())) << entry.path();
    ++count;
  }
  EXPECT_GT(count, 0);
}

// The inputs on which yaml-cpp 0.7 never returned (found by the scenario
// fuzzer, replayed by fuzz_regressions too): each refused at once, with its
// line.
TEST(Scenario, TheInputsOnWhichYamlCppLoopedAreRefusedWithTheirLine) {
  const std::filesystem::path folder =
      std::filesystem::path(BAXTER_SOURCE_DIR) / "tests/fuzz/regressions/scenario_fuzz";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    const std::string path = entry.path().string();
    const auto start = std::chrono::steady_clock::now();
    const std::string error = errorOf(path);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(error.rfind(path + ":", 0), 0u) << error;
    EXPECT_NE(error.find(": not valid YAML"), std::string::npos) << error;
    EXPECT_LT(seconds, yamlParseLimits(0).cpu_seconds) << path;
    ++count;
  }
  EXPECT_GE(count, 5);
}

TEST(Scenario, AStrayCommaOrBracketIsNamedWhereItIs) {
  const std::string anchored = writeScenario("anchored_comma", "&anchor, {a: 1}\n");
  EXPECT_NE(errorOf(anchored).find(anchored + ":1: not valid YAML: ',' cannot begin a value"),
            std::string::npos)
      << errorOf(anchored);
  // Within a line too, where no textual check looks (yaml-cpp 0.7's LoadAll
  // loops on both).
  for (const char* text : {"[a, b], c\n", "\"a\" , b\n"}) {
    const std::string path = writeScenario("comma_within_a_line", text);
    EXPECT_NE(errorOf(path).find(path + ":1: not valid YAML: ',' cannot begin a value"), std::string::npos)
        << errorOf(path);
  }
  const std::string bracket = writeScenario("stray_bracket", "name: a\n]\n");
  EXPECT_NE(errorOf(bracket).find(bracket + ":2: not valid YAML"), std::string::npos) << errorOf(bracket);
}

// The guard does not depend on knowing the shape: yaml-cpp's own LoadAll,
// which never returns on a lone ',', is stopped by its time limit.
TEST(Scenario, TheYamlGuardStopsAParserThatNeverReturns) {
  TimeLimits limits;
  limits.cpu_seconds = 1;
  limits.wall_seconds = 30;
  const auto start = std::chrono::steady_clock::now();
  try {
    requireYamlParseFinishes([] { YAML::LoadAll(",\n"); }, "loops.yaml", limits);
    ADD_FAILURE() << "yaml-cpp's LoadAll returned on ','";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(
        std::string(e.what()).find("loops.yaml: the YAML parser did not finish within 1 s of processor time "
                                   "(yaml-cpp 0.7 loops on some malformed flow syntax)"),
        std::string::npos)
        << e.what();
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
            limits.wall_seconds);
}

// A normal scenario still loads through the guard, in milliseconds (a fork
// of this process and a parse in the child before the parse here).
TEST(Scenario, AScenarioLoadsThroughTheGuardInMilliseconds) {
  const std::string path = std::string(BAXTER_SOURCE_DIR) + "/scenarios/default.yaml";
  auto processorSeconds = [] {
    double total = 0;
    for (const int who : {RUSAGE_SELF, RUSAGE_CHILDREN}) {
      struct rusage usage {};
      getrusage(who, &usage);
      total += usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
               (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) * 1e-6;
    }
    return total;
  };
  const int loads = 20;
  const double cpu_start = processorSeconds();
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < loads; ++i) ASSERT_NO_THROW(loadScenario(path));
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / loads;
  const double cpu_ms = (processorSeconds() - cpu_start) * 1e3 / loads;
  std::printf("default.yaml: %.2f ms per load (guarded), %.2f ms of processor time\n", ms, cpu_ms);
  EXPECT_FALSE(loadScenario(path).name.empty());
  EXPECT_LT(ms, 1000.0);
}

}  // namespace
}  // namespace baxter
