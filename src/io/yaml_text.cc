#include "io/yaml_text.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "io/text_file.h"

namespace baxter {

namespace {

// Deeper than any file of this project nests; also ends the walk of an
// alias that contains itself.
constexpr int kMaxYamlDepth = 64;
// Aliases can make a small file a huge tree: the walk gives up past this.
constexpr long kMaxYamlNodes = 1000000;

int lineOf(const YAML::Node& node) { return node.Mark().is_null() ? 1 : node.Mark().line + 1; }
int lineOf(const YAML::Mark& mark) { return mark.is_null() ? 1 : std::max(mark.line + 1, 1); }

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
int secondDocumentLine(const std::string& text, const YAML::Node& first, const YAML::Mark& second) {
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

// A cheap early refusal with a precise message, kept from before the guard
// (which does not depend on it): a flow entry ',' that begins a line
// outside any flow collection, on which yaml-cpp 0.7's LoadAll never
// returns. The line of the offence, 0 if none. Quotes and comments are
// skipped; the depth of [ and { is counted naively, which is enough here.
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

// Where each document starts and where its root node is, from the
// parser's events.
struct DocumentMarks {
  YAML::Mark start = YAML::Mark::null_mark();
  YAML::Mark root = YAML::Mark::null_mark();
};

class DocumentMarksHandler : public YAML::EventHandler {
 public:
  explicit DocumentMarksHandler(DocumentMarks& marks) : marks_(marks) {}
  void OnDocumentStart(const YAML::Mark& mark) override { marks_.start = mark; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string&) override {
    node(mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    node(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    node(mark);
  }
  void OnMapEnd() override {}

 private:
  void node(const YAML::Mark& mark) {
    if (!seen_) marks_.root = mark;
    seen_ = true;
  }
  DocumentMarks& marks_;
  bool seen_ = false;
};

bool samePlace(const YAML::Mark& a, const YAML::Mark& b) {
  return a.pos == b.pos && a.line == b.line && a.column == b.column;
}

std::runtime_error notValidYaml(const std::string& name, const YAML::Mark& mark, const std::string& problem) {
  return std::runtime_error(name + ":" + std::to_string(lineOf(mark)) + ": not valid YAML: " + problem);
}

// The parse itself, bounded without the guard for the shapes known to
// loop: yaml-cpp 0.7's LoadAll asks for documents until the parser has no
// tokens left, and a token that no node can begin with (a ',', ']' or '}'
// where a value should be) is never consumed, so LoadAll collects empty
// documents for ever (yaml-cpp issue 1040; fixed upstream after 0.7). Each
// document that consumes a token brings the end nearer; one that consumes
// none starts where the next one starts. So the documents are walked here,
// three at most (the first, a second one, which is refused, and one more to
// tell a second document from a document that consumed nothing), and a
// document that starts where the one before it started is refused at its
// token.
YAML::Node parseOneDocument(const std::string& text, const std::string& name) {
  std::vector<DocumentMarks> documents;
  YAML::Node first;
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    while (documents.size() < 3) {
      DocumentMarks marks;
      DocumentMarksHandler handler(marks);
      if (!parser.HandleNextDocument(handler)) break;
      documents.push_back(marks);
    }
    for (std::size_t i = 0; i + 1 < documents.size(); ++i) {
      if (!samePlace(documents[i].start, documents[i + 1].start)) continue;
      const YAML::Mark at = documents[i].start;
      const bool shown = at.pos >= 0 && static_cast<std::size_t>(at.pos) < text.size() &&
                         std::isgraph(static_cast<unsigned char>(text[static_cast<std::size_t>(at.pos)]));
      throw notValidYaml(
          name, at,
          (shown ? "'" + std::string(1, text[static_cast<std::size_t>(at.pos)]) + "'" : std::string("this")) +
              " cannot begin a value (a stray ',' or closing bracket?)");
    }
    // The first document as a tree: yaml-cpp's own builder, one document.
    if (!documents.empty()) first = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw notValidYaml(name, e.mark, e.msg);
  }
  if (documents.size() > 1) {
    throw std::runtime_error(name + ":" + std::to_string(secondDocumentLine(text, first, documents[1].root)) +
                             ": a second YAML document (after ---); a file holds one");
  }
  if (documents.empty() || first.IsNull() || (first.IsMap() && first.size() == 0)) {
    throw std::runtime_error(name + ":1: has no fields");
  }
  long visited = 0;
  refuseDuplicateKeys(first, name, "", 0, visited);
  return first;
}

std::string secondsText(double value) {
  std::ostringstream out;
  out << std::ceil(value);
  return out.str();
}

}  // namespace

TimeLimits yamlParseLimits(std::size_t text_bytes) {
  TimeLimits limits;
  limits.cpu_seconds = 5.0 + std::ceil(static_cast<double>(text_bytes) / (256 * 1024));
  limits.wall_seconds = 10 * limits.cpu_seconds;
  limits.extra_memory_bytes = (std::size_t{1} << 30) + 128 * text_bytes;
  return limits;
}

void requireYamlParseFinishes(const std::function<void()>& parse, const std::string& name_for_errors,
                              const TimeLimits& limits) {
  const TimeLimitedOutcome outcome = runTimeLimited(parse, limits);
  using Kind = TimeLimitedOutcome::Kind;
  switch (outcome.kind) {
    case Kind::kFinished:
      return;
    case Kind::kTimedOut: {
      const bool by_the_clock = outcome.cpu_seconds < std::ceil(limits.cpu_seconds) - 0.5;
      throw std::runtime_error(name_for_errors + ": the YAML parser did not finish within " +
                               (by_the_clock ? secondsText(limits.wall_seconds) + " s"
                                             : secondsText(limits.cpu_seconds) + " s of processor time") +
                               " (yaml-cpp 0.7 loops on some malformed flow syntax); check the commas and "
                               "brackets ([ ], { }) in it");
    }
    case Kind::kOutOfMemory:
      throw std::runtime_error(
          name_for_errors + ": the YAML parser needed more than " +
          std::to_string(limits.extra_memory_bytes >> 20) +
          " MiB (yaml-cpp 0.7 grows without end on some malformed flow syntax); check the "
          "commas and brackets ([ ], { }) in it");
    case Kind::kFailed:
      throw std::runtime_error(name_for_errors + ": the YAML parser failed (" + outcome.describe() +
                               "); the file is refused");
    case Kind::kNotStarted:
      throw std::runtime_error(name_for_errors + ": the YAML parser's guarded process " + outcome.describe());
  }
}

namespace {
bool parse_guard_enabled = true;
}  // namespace

void setYamlParseGuard(bool enabled) { parse_guard_enabled = enabled; }

YAML::Node loadYamlText(const std::string& text, const std::string& name_for_errors) {
  if (const int line = strayFlowEntryLine(text)) {
    throw std::runtime_error(name_for_errors + ":" + std::to_string(line) +
                             ": not valid YAML: a line cannot start with ',' outside [ ] or { }");
  }
  // The guard: the same parse in a child process first, so that an input
  // that loops in a way parseOneDocument does not know ends in a refusal,
  // not a hang. Its result (the node or the error) is the parse below.
  if (parse_guard_enabled)
    requireYamlParseFinishes(
        [&] {
          try {
            parseOneDocument(text, name_for_errors);
          } catch (const std::runtime_error&) {
            // Refused: finished all the same.
          }
        },
        name_for_errors, yamlParseLimits(text.size()));
  return parseOneDocument(text, name_for_errors);
}

YAML::Node loadYamlFile(const std::string& path, const std::string& purpose) {
  return loadYamlText(readTextFile(path, purpose), path);
}

}  // namespace baxter
