#include "report/report_html.h"

#include <sstream>
#include <utility>
#include <vector>

#include "report/metric_table.h"
#include "report/plot_script.h"

namespace baxter {

std::string htmlEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else if (c == '\'')
      out += "&#39;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

namespace {

// What failed, as a heading says it.
std::string failureHeading(const std::string& failure) {
  static const std::vector<std::pair<std::string, std::string>> kHeadings = {
      {"sheet_not_found", "the hand camera did not find the sheet's four dots; nothing was drawn"},
      {"sheet_not_touched", "the pen found no paper under a dot it was to touch; nothing was drawn"},
      {"out_of_reach", "the drawing is out of the right arm's reach; nothing was drawn"},
      {"no_final_picture", "the hand camera gave no picture of the drawing; it could not be judged"},
      {"interrupted", "the run was interrupted"},
      {"robot_fault", "the robot was stopped"},
      {"safe_stop", "the controller stopped the drawing"},
      {"bounds_missed", "the drawing missed its bounds"}};
  for (const auto& [name, heading] : kHeadings) {
    if (name == failure) return heading;
  }
  return failure.empty() ? "the drawing did not pass" : failure;
}

}  // namespace

std::string reportHtml(const nlohmann::json& metrics, const RunContext& context,
                       const std::string& plots_missing,
                       const std::vector<std::pair<std::string, std::string>>& pictures) {
  std::ostringstream h;
  const std::string name = context.scenario ? context.scenario->name : "drawing";
  h << "<!DOCTYPE html>\n<html><head><meta charset='utf-8'><title>" << htmlEscape(name) << "</title>\n"
    << "<style>body{font-family:sans-serif;margin:2em;max-width:1400px}img{max-width:100%;border:1px solid "
       "#ccc}"
       "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:3px 8px;text-align:left}"
       ".grid{display:grid;grid-template-columns:repeat(3,1fr);gap:1em}figure{margin:0}"
       ".failed{color:#fff;background:#b00020;padding:.3em .6em}.passed{color:#fff;background:#1b7a2e;"
       "padding:.3em .6em}</style></head><body>\n";
  h << "<h1>" << htmlEscape(name) << "</h1>\n";
  if (context.scenario && !context.scenario->description.empty()) {
    h << "<p>" << htmlEscape(context.scenario->description) << "</p>\n";
  }
  const bool completed = metrics.value("completed", false);
  if (metrics.value("passed", completed)) {
    h << "<h2 class='passed'>PASSED</h2>\n";
  } else {
    h << "<h2 class='failed'>FAILED: " << htmlEscape(failureHeading(metrics.value("failure", std::string())))
      << "</h2>\n";
    if (!completed)
      h << "<p><b>Why:</b> " << htmlEscape(metrics.value("stop_reason", std::string("stopped early")))
        << "</p>\n";
    if (metrics.contains("bounds_missed")) {
      h << "<ul>\n";
      for (const auto& missed : metrics["bounds_missed"]) {
        h << "<li>bound missed: "
          << htmlEscape(missed.is_string() ? missed.get<std::string>() : missed.dump()) << "</li>\n";
      }
      h << "</ul>\n";
    }
  }
  h << "<div class='grid'>\n";
  for (const auto& [file, caption] : pictures) {
    h << "<figure><a href='" << htmlEscape(file) << "'><img src='" << htmlEscape(file) << "'></a><figcaption>"
      << htmlEscape(caption) << "</figcaption></figure>\n";
  }
  h << "</div>\n<h2>Metrics</h2>\n<table>\n";
  for (const auto& [key, value] : metrics.items()) {
    if (key == "versions") continue;
    if (value.is_array() && value.size() > 4) {  // per-stroke figures: in metrics.json
      h << "<tr><th>" << htmlEscape(key) << "</th><td>" << value.size()
        << " entries, in metrics.json</td><td>" << htmlEscape(findMetric(key) ? findMetric(key)->meaning : "")
        << "</td></tr>\n";
      continue;
    }
    const MetricInfo* info = findMetric(key);
    std::string note = info ? metricNote(*info) : "";
    if (info) note = std::string(info->meaning) + (note.empty() ? "" : " (" + note + ")");
    h << "<tr><th>" << htmlEscape(key) << "</th><td>" << htmlEscape(value.dump()) << "</td><td>"
      << htmlEscape(note) << "</td></tr>\n";
  }
  h << "</table>\n";
  if (plots_missing.empty()) {
    h << "<h2>Plots</h2>\n";
    for (const char* plot : kPlotFiles) {
      h << "<p><img src='" << plot << "'></p>\n";
    }
  } else {
    h << "<p>No plots: " << htmlEscape(plots_missing) << ".</p>\n";
  }
  h << "<h2>Versions</h2><p>";
  for (const auto& [library, version] : metrics["versions"].items()) {
    h << htmlEscape(library) << " " << htmlEscape(version.get<std::string>()) << "; ";
  }
  h << "</p>\n<p>Files: <a href='metrics.json'>metrics.json</a>, <a href='log.csv'>log.csv</a>, "
       "<a href='scenario.yaml'>scenario.yaml</a>, <a "
       "href='strokes.svg'>strokes.svg</a></p>\n</body></html>\n";
  return h.str();
}

}  // namespace baxter
