// libFuzzer target: the scenario loader on arbitrary bytes, its YAML parse
// unguarded (a hang is a finding, caught by libFuzzer's -timeout and, in
// the replays, by the test's timeout). loadScenario
// reads a path (relative inputs are found beside it), so the bytes go to a
// file of this process's own first.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <string>

#include "io/yaml_text.h"
#include "scenario/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // yaml-cpp in this process: what goes wrong in it is the finding.
  static const bool unguarded = (baxter::setYamlParseGuard(false), true);
  (void)unguarded;
  static const std::string path = "/tmp/baxter_scenario_fuzz_" + std::to_string(::getpid()) + ".yaml";
  FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) return 0;
  const bool written = std::fwrite(data, 1, size, file) == size;
  std::fclose(file);
  if (!written) return 0;
  try {
    baxter::loadScenario(path);
  } catch (const std::exception&) {
  }
  return 0;
}
