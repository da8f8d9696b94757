// Reading a YAML document field by field with validation that names the
// file, the line, the field and the value, and writing back every field
// with its effective value (defaults filled in).
#pragma once

#include <yaml-cpp/yaml.h>
#include <array>
#include <string>
#include <vector>

// loadYamlText, loadYamlFile: moved to io/, still reached through here.
#include "io/yaml_text.h"

namespace baxter {

// One map of a YAML document. Each read records the field's effective value;
// finish() rejects keys nobody read.
class YamlSection {
 public:
  YamlSection(const YAML::Node& node, std::string file, std::string path);

  // A number in [min, max]; absent: the value stays (the default).
  void number(const std::string& key, double& value, double min, double max);
  void integer(const std::string& key, int& value, int min, int max);
  void boolean(const std::string& key, bool& value);
  // A text from a list of accepted ones (empty list: any text).
  void text(const std::string& key, std::string& value, const std::vector<std::string>& accepted = {});
  // A list of n numbers, each in [min, max].
  template <size_t N>
  void numbers(const std::string& key, std::array<double, N>& value, double min, double max) {
    numbers(key, value.data(), N, min, max);
  }
  void numbers(const std::string& key, double* value, size_t count, double min, double max);
  // A nested map (absent: an empty one, so that defaults are recorded).
  YamlSection section(const std::string& key);
  // Whether the document has the key.
  bool has(const std::string& key) const;
  // Rejects the keys that were not read.
  void finish() const;
  // The effective values read so far.
  YAML::Node& effective() { return effective_; }

  // "file:line: field: ..." for an error at this section's key.
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;

 private:
  std::string where(const std::string& key) const;
  YAML::Node node_;
  std::string file_;
  std::string path_;
  YAML::Node effective_;
  std::vector<std::string> read_;
};

}  // namespace baxter
