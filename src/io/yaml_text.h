// Reading YAML text (scenarios, joint poses) with strict checks and a
// guard: yaml-cpp 0.7 never returns on some malformed input, so every
// document is first parsed in a child process under a time limit
// (io/time_limited.h), and parsed here only once that child finished.
#pragma once

#include <yaml-cpp/yaml.h>
#include <functional>
#include <string>

#include "io/time_limited.h"

namespace baxter {

// Parses text holding exactly one YAML document with at least one field and
// no key twice in any map (a file that says nothing, says it twice or says
// two things must not quietly run something else); throws "name:line: ..."
// with name_for_errors standing for the file. Throws one line naming the
// file when the parser does not finish within yamlParseLimits().
YAML::Node loadYamlText(const std::string& text, const std::string& name_for_errors);

// loadYamlText of a regular file of bounded size (io/text_file.h); throws
// naming the file and, for a problem in it, the line.
YAML::Node loadYamlFile(const std::string& path, const std::string& purpose);

// Whether loadYamlText parses in a guarded child first (the default). A
// fuzzer turns the guard off: a crash or a hang inside yaml-cpp is then its
// finding (libFuzzer's own timeout catches the hang) instead of a refusal,
// and it runs a hundred times as many inputs a second.
void setYamlParseGuard(bool enabled);

// The limits of the guard for a text of that many bytes: 5 s of processor
// time, and 1 s more for each 256 KiB (yaml-cpp reads about 1.7 MB a
// second, and the guard's child parses the text twice); ten times as long
// in wall-clock time; 1 GiB and 128 bytes for each byte of text of memory.
TimeLimits yamlParseLimits(std::size_t text_bytes);

// The guard itself: runs parse (calls into yaml-cpp) in a child process
// within limits and throws "name: the YAML parser did not finish within
// N s ..." (or why else it did not finish) unless it finished, returning
// or throwing. loadYamlText calls it; tests hand it a parse that never ends.
void requireYamlParseFinishes(const std::function<void()>& parse, const std::string& name_for_errors,
                              const TimeLimits& limits);

}  // namespace baxter
