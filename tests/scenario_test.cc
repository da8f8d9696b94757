// Scenario files: every field checked, errors that name the file, the line,
// the field and the value, and an effective scenario that reads back the same.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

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
  EXPECT_EQ(scenario.input.shape, "circle");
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

TEST(Scenario, EveryScenarioOfTheProjectLoads) {
  const std::filesystem::path root = std::filesystem::path(modelsDirectory()).parent_path() / "scenarios";
  int count = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    if (entry.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(loadScenario(entry.path().string())) << entry.path();
    ++count;
  }
  EXPECT_GT(count, 0);
}

}  // namespace
}  // namespace baxter
