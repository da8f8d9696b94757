#include "scenario/yaml_fields.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "io/text_file.h"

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

namespace {

// Deeper than any file of this project nests; also ends the walk of an
// alias that contains itself.
constexpr int kMaxYamlDepth = 64;
// Aliases can make a small file a huge tree: the walk gives up past this.
constexpr long kMaxYamlNodes = 1000000;

int lineOf(const YAML::Node& node) { return node.Mark().is_null() ? 1 : node.Mark().line + 1; }

std::string keyText(const YAML::Node& key) {
  if (key.IsScalar()) return key.Scalar();
  YAML::Emitter out;
  out << YAML::Flow << key;
  return out.c_str();
}

// Refuses a key that a map holds twice (yaml-cpp keeps both, and lookups
// see only the first), at any depth.
void refuseDuplicateKeys(const YAML::Node& node, const std::string& name, const std::string& path, int depth,
                         long& visited) {
  if (++visited > kMaxYamlNodes) {
    throw std::runtime_error(name + ":" + std::to_string(lineOf(node)) + ": more than " +
                             std::to_string(kMaxYamlNodes) + " values (aliases expanded)");
  }
  if (depth > kMaxYamlDepth) {
    throw std::runtime_error(name + ":" + std::to_string(lineOf(node)) + ": nested deeper than " +
                             std::to_string(kMaxYamlDepth) + " levels");
  }
  if (node.IsMap()) {
    std::map<std::string, int> seen;  // key: line (a map: a file of many keys stays fast)
    for (const auto& entry : node) {
      const std::string key = keyText(entry.first);
      const std::string child = path.empty() ? key : path + "." + key;
      const auto [earlier, first] = seen.emplace(key, lineOf(entry.first));
      if (!first) {
        throw std::runtime_error(name + ":" + std::to_string(lineOf(entry.first)) + ": " + child +
                                 ": duplicate key, first at line " + std::to_string(earlier->second));
      }
      refuseDuplicateKeys(entry.second, name, child, depth + 1, visited);
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      refuseDuplicateKeys(node[i], name, path + "[" + std::to_string(i) + "]", depth + 1, visited);
    }
  }
}

// The line of the "---" that starts the second document: the first one
// after the first document's first node (the second one when the first
// document is empty); else the line of the second document's first node.
int secondDocumentLine(const std::string& text, const YAML::Node& first, const YAML::Node& second) {
  const bool first_has_content = !first.IsNull() && !first.Mark().is_null();
  int line = 1, markers = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    const std::string row = text.substr(start, end - start);
    if (row.rfind("---", 0) == 0 && (row.size() == 3 || std::isspace(static_cast<unsigned char>(row[3])))) {
      ++markers;
      if (first_has_content ? line > first.Mark().line + 1 : markers == 2) return line;
    }
    start = end + 1;
    ++line;
  }
  return lineOf(second);
}

}  // namespace

namespace {

// yaml-cpp 0.7 never returns (its memory grows without end) on a flow
// entry ',' that begins a line outside any flow collection (found by the
// scenario fuzzer): refused before the parser sees it. The line of the
// offence, 0 if none. Quotes and comments are skipped; the depth of [ and {
// is counted naively, which is enough for this check.
int strayFlowEntryLine(const std::string& text) {
  int number = 1, depth = 0;
  bool line_start = true;
  char quote = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++number;
      line_start = true;
      continue;
    }
    if (quote) {
      if (c == quote) quote = 0;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r') continue;
    if (c == '#' && (i == 0 || std::isspace(static_cast<unsigned char>(text[i - 1])))) {
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
      continue;
    }
    if (line_start && c == ',' && depth <= 0) return number;
    line_start = false;
    if (c == '"' || c == '\'') quote = c;
    if (c == '[' || c == '{') ++depth;
    if ((c == ']' || c == '}') && depth > 0) --depth;
  }
  return 0;
}

}  // namespace

YAML::Node loadYamlText(const std::string& text, const std::string& name_for_errors) {
  if (const int line = strayFlowEntryLine(text)) {
    throw std::runtime_error(name_for_errors + ":" + std::to_string(line) +
                             ": not valid YAML: a line cannot start with ',' outside [ ] or { }");
  }
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(name_for_errors + ":" + std::to_string(std::max(e.mark.line + 1, 1)) +
                             ": not valid YAML: " + e.msg);
  }
  if (documents.size() > 1) {
    throw std::runtime_error(name_for_errors + ":" +
                             std::to_string(secondDocumentLine(text, documents[0], documents[1])) +
                             ": a second YAML document (after ---); a file holds one");
  }
  if (documents.empty() || documents[0].IsNull() || (documents[0].IsMap() && documents[0].size() == 0)) {
    throw std::runtime_error(name_for_errors + ":1: has no fields");
  }
  long visited = 0;
  refuseDuplicateKeys(documents[0], name_for_errors, "", 0, visited);
  return documents[0];
}

YAML::Node loadYamlFile(const std::string& path, const std::string& purpose) {
  return loadYamlText(readTextFile(path, purpose), path);
}

}  // namespace baxter
