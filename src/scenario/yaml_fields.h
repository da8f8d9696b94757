// Reading a YAML document field by field with validation that names the
// file, the line, the field and the value, and writing back every field
// with its effective value (defaults filled in).
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

// loadYamlText, loadYamlFile: moved to io/, still reached through here.
#include "io/yaml_text.h"

namespace baxter {

// One map of a YAML document. Each read records the field's effective value;
// finish() rejects keys nobody read.
//
// It is the archive of the configuration structs' serialize(archive)
// functions (each struct lists every field once, with its range, beside its
// definition): number, integer, boolean, text, numbers, point, scaled,
// scaledPair, choice, object, group and check.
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
  void point(const std::string& key, Eigen::Vector3d& value, double min, double max) {
    numbers(key, value.data(), 3, min, max);
  }
  void integer(const std::string& key, std::uint64_t& value, std::uint64_t min, std::uint64_t max);
  // A value kept in SI units and written in others (mm, degrees): the file
  // holds value * scale, in [min, max]; a field the file does not give
  // keeps its value exactly.
  void scaled(const std::string& key, double& value, double scale, double min, double max);
  // Two such values written as one list of two ([width, height]).
  void scaledPair(const std::string& key, double& first, double& second, double scale, double min,
                  double max);
  // One of an enum's values by its name.
  template <class Enum, size_t N>
  void choice(const std::string& key, Enum& value, const std::pair<Enum, const char*> (&names)[N]) {
    std::vector<std::string> accepted;
    std::string current;
    for (const auto& [named, name] : names) {
      accepted.push_back(name);
      if (named == value) current = name;
    }
    text(key, current, accepted);
    for (const auto& [named, name] : names)
      if (current == name) value = named;
  }
  // A nested map bound by the value's own serialize(archive); unknown keys
  // refused.
  template <class T>
  void object(const std::string& key, T& value) {
    YamlSection child = section(key);
    value.serialize(child);
    child.finish();
  }
  // A nested map bound by bind(section).
  template <class Bind>
  void group(const std::string& key, Bind&& bind) {
    YamlSection child = section(key);
    bind(child);
    child.finish();
  }
  // Fails at key with the problem unless the condition holds (a rule between
  // fields, checked after they are read).
  void check(bool condition, const std::string& key, const std::string& problem) const {
    if (!condition) fail(key, problem);
  }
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
  // The whole number at key in [min, max], or current when it is absent.
  long long wholeNumber(const std::string& key, long long current, long long min, long long max);
  YAML::Node node_;
  std::string file_;
  std::string path_;
  YAML::Node effective_;
  std::vector<std::string> read_;
};

}  // namespace baxter
