// The effective scenario a run writes (scenario.yaml) reads back to the
// same scenario: for every file in scenarios/, what a result records is
// enough to run it again.
#include <gtest/gtest.h>

#include <filesystem>

#include "scenario/scenario.h"

namespace baxter {
namespace {

namespace fs = std::filesystem;

TEST(ScenarioRoundTrip, EveryScenarioReadsBackFromItsEffectiveFile) {
  int files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(std::string(BAXTER_SOURCE_DIR) + "/scenarios")) {
    // sweeps/ holds sweep files, not scenarios (tests/sweep_test.cc loads them).
    if (entry.path().extension() != ".yaml" || entry.path().parent_path().filename() == "sweeps") continue;
    ++files;
    const Scenario original = loadScenario(entry.path().string());
    const std::string written = effectiveScenarioText(original);
    const Scenario again =
        loadScenarioText(written, entry.path().string(), entry.path().parent_path().string());
    EXPECT_EQ(effectiveScenarioText(again), written) << entry.path();
    EXPECT_EQ(again.name, original.name);
    EXPECT_EQ(again.twin.seed, original.twin.seed);
    EXPECT_EQ(again.controller.type, original.controller.type);
    EXPECT_EQ(again.input.path, original.input.path);
    EXPECT_EQ(again.bounds.size(), original.bounds.size()) << entry.path();
  }
  EXPECT_GE(files, 30);
}

}  // namespace
}  // namespace baxter
