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

std::string reportHtml(const nlohmann::json& metrics, const RunContext& context,
                       const std::string& plots_missing) {
  std::ostringstream h;
  const std::string name = context.scenario ? context.scenario->name : "drawing";
  h << "<!DOCTYPE html>\n<html><head><meta charset='utf-8'><title>" << htmlEscape(name) << "</title>\n"
    << "<style>body{font-family:sans-serif;margin:2em;max-width:1400px}img{max-width:100%;border:1px solid "
       "#ccc}"
       "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:3px 8px;text-align:left}"
       ".grid{display:grid;grid-template-columns:repeat(3,1fr);gap:1em}figure{margin:0}</style></"
       "head><body>\n";
  h << "<h1>" << htmlEscape(name) << "</h1>\n";
  if (context.scenario && !context.scenario->description.empty()) {
    h << "<p>" << htmlEscape(context.scenario->description) << "</p>\n";
  }
  if (!metrics.value("completed", true)) {
    h << "<p><b>Stopped early:</b> " << htmlEscape(metrics.value("stop_reason", std::string())) << "</p>\n";
  }
  h << "<div class='grid'>\n";
  std::vector<std::pair<std::string, std::string>> pictures = {{"expected.png", "Expected"},
                                                               {"planned.png", "Planned (measured pen tip)"},
                                                               {"drawn.png", "Drawn (camera)"}};
  if (metrics.contains("truth_coverage")) {
    pictures.push_back({"truth.png", "Drawn (the twin's true ink)"});
    pictures.push_back({"truth_breaks.png", "True ink along the strokes: missing red, extra blue"});
  }
  if (metrics.contains("breaks"))
    pictures.push_back({"breaks.png", "Camera along the strokes: missing red, extra blue"});
  pictures.push_back({"camera_before.png", "Camera before"});
  pictures.push_back({"camera_after.png", "Camera after"});
  for (const auto& [file, caption] : pictures) {
    h << "<figure><img src='" << file << "'><figcaption>" << caption << "</figcaption></figure>\n";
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
