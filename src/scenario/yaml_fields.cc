#include "scenario/yaml_fields.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace baxter {

YamlSection::YamlSection(const YAML::Node& node, std::string file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)), effective_(YAML::NodeType::Map) {
  if (node_ && !node_.IsNull() && !node_.IsMap()) {
    throw std::runtime_error(file_ + ":" + std::to_string(node_.Mark().line + 1) + ": " +
                             (path_.empty() ? std::string("the document") : path_) +
                             " must be a map of fields");
  }
}

std::string YamlSection::where(const std::string& key) const {
  const YAML::Node child = node_ && node_.IsMap() ? node_[key] : YAML::Node();
  const int line = child ? child.Mark().line + 1 : (node_ ? node_.Mark().line + 1 : 0);
  return file_ + ":" + std::to_string(std::max(line, 1)) + ": " + (path_.empty() ? key : path_ + "." + key);
}

void YamlSection::fail(const std::string& key, const std::string& problem) const {
  throw std::runtime_error(where(key) + ": " + problem);
}

bool YamlSection::has(const std::string& key) const { return node_ && node_.IsMap() && node_[key]; }

namespace {

std::string scalarText(const YAML::Node& node) {
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a map";
  return "nothing";
}

std::string format(double value) {
  std::ostringstream out;
  out.precision(12);
  out << value;
  return out.str();
}

// A number as the effective file shows it: a plain scalar, 12 digits.
YAML::Node numberNode(double value) { return YAML::Node(format(value)); }

}  // namespace

void YamlSection::number(const std::string& key, double& value, double min, double max) {
  read_.push_back(key);
  if (has(key)) {
    const YAML::Node n = node_[key];
    double parsed = 0;
    try {
      if (!n.IsScalar()) throw YAML::Exception(n.Mark(), "");
      parsed = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(key, scalarText(n) + " is not a number");
    }
    if (!std::isfinite(parsed)) fail(key, scalarText(n) + " is not a finite number");
    if (parsed < min || parsed > max) {
      fail(key, format(parsed) + " is out of range [" + format(min) + ", " + format(max) + "]");
    }
    value = parsed;
  }
  effective_[key] = numberNode(value);
}

long long YamlSection::wholeNumber(const std::string& key, long long current, long long min, long long max) {
  read_.push_back(key);
  if (!has(key)) return current;
  const YAML::Node n = node_[key];
  long long parsed = 0;
  try {
    if (!n.IsScalar()) throw YAML::Exception(n.Mark(), "");
    parsed = n.as<long long>();
  } catch (const YAML::Exception&) {
    fail(key, scalarText(n) + " is not a whole number");
  }
  if (parsed < min || parsed > max) {
    fail(key, std::to_string(parsed) + " is out of range [" + std::to_string(min) + ", " +
                  std::to_string(max) + "]");
  }
  return parsed;
}

void YamlSection::integer(const std::string& key, int& value, int min, int max) {
  value = static_cast<int>(wholeNumber(key, value, min, max));
  effective_[key] = value;
}

void YamlSection::boolean(const std::string& key, bool& value) {
  read_.push_back(key);
  if (has(key)) {
    const YAML::Node n = node_[key];
    try {
      if (!n.IsScalar()) throw YAML::Exception(n.Mark(), "");
      value = n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(key, scalarText(n) + " is not true or false");
    }
  }
  effective_[key] = value;
}

void YamlSection::text(const std::string& key, std::string& value, const std::vector<std::string>& accepted) {
  read_.push_back(key);
  if (has(key)) {
    const YAML::Node n = node_[key];
    if (!n.IsScalar()) fail(key, scalarText(n) + " is not a text");
    const std::string parsed = n.Scalar();
    if (!accepted.empty() && std::find(accepted.begin(), accepted.end(), parsed) == accepted.end()) {
      std::string list;
      for (const std::string& a : accepted) list += (list.empty() ? "" : ", ") + a;
      fail(key, "'" + parsed + "' is not one of " + list);
    }
    value = parsed;
  }
  effective_[key] = value;
}

void YamlSection::numbers(const std::string& key, double* value, size_t count, double min, double max) {
  read_.push_back(key);
  if (has(key)) {
    const YAML::Node n = node_[key];
    if (!n.IsSequence() || n.size() != count) {
      fail(key, scalarText(n) + " is not a list of " + std::to_string(count) + " numbers");
    }
    for (size_t i = 0; i < count; ++i) {
      double parsed = 0;
      try {
        parsed = n[i].as<double>();
      } catch (const YAML::Exception&) {
        fail(key, "item " + std::to_string(i + 1) + ", " + scalarText(n[i]) + ", is not a number");
      }
      if (!std::isfinite(parsed)) {
        fail(key, "item " + std::to_string(i + 1) + ", " + scalarText(n[i]) + ", is not a finite number");
      }
      if (parsed < min || parsed > max) {
        fail(key, "item " + std::to_string(i + 1) + ", " + format(parsed) + ", is out of range [" +
                      format(min) + ", " + format(max) + "]");
      }
      value[i] = parsed;
    }
  }
  YAML::Node list(YAML::NodeType::Sequence);
  for (size_t i = 0; i < count; ++i) list.push_back(numberNode(value[i]));
  list.SetStyle(YAML::EmitterStyle::Flow);
  effective_[key] = list;
}

void YamlSection::integer(const std::string& key, std::uint64_t& value, std::uint64_t min,
                          std::uint64_t max) {
  // Seeds and counts: far below 2^63.
  const auto limit = [](std::uint64_t v) {
    return static_cast<long long>(std::min<std::uint64_t>(v, std::numeric_limits<long long>::max()));
  };
  value = static_cast<std::uint64_t>(wholeNumber(key, limit(value), limit(min), limit(max)));
  effective_[key] = value;
}

void YamlSection::scaled(const std::string& key, double& value, double scale, double min, double max) {
  double shown = value * scale;
  const bool given = has(key);
  number(key, shown, min, max);
  if (given) value = shown / scale;
}

void YamlSection::scaledPair(const std::string& key, double& first, double& second, double scale, double min,
                             double max) {
  std::array<double, 2> shown{first * scale, second * scale};
  const bool given = has(key);
  numbers(key, shown, min, max);
  if (given) {
    first = shown[0] / scale;
    second = shown[1] / scale;
  }
}

YamlSection YamlSection::section(const std::string& key) {
  read_.push_back(key);
  YamlSection child(has(key) ? node_[key] : YAML::Node(), file_, path_.empty() ? key : path_ + "." + key);
  effective_[key] = child.effective_;  // nodes share: later reads show up here
  return child;
}

void YamlSection::finish() const {
  if (!node_ || !node_.IsMap()) return;
  for (const auto& entry : node_) {
    const std::string key = entry.first.as<std::string>();
    if (std::find(read_.begin(), read_.end(), key) == read_.end()) {
      std::string known;
      for (const std::string& k : read_) known += (known.empty() ? "" : ", ") + k;
      throw std::runtime_error(file_ + ":" + std::to_string(entry.first.Mark().line + 1) + ": " +
                               (path_.empty() ? key : path_ + "." + key) +
                               ": unknown field (known here: " + known + ")");
    }
  }
}

}  // namespace baxter
