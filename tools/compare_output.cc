#include "compare_output.h"

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "report/drawing_score.h"
#include "report/metric_table.h"
#include "report/report_html.h"

namespace baxter {

namespace {

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string mdField(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : c == '\n' ? std::string(" ") : std::string(1, c);
  return out;
}

std::string controllerOf(const CompareSummary& summary, const std::string& name) {
  const auto found = summary.controller_of.find(name);
  return found == summary.controller_of.end() ? std::string() : found->second;
}

const ScenarioStatistics& statsOf(const CompareSummary& summary, const std::string& name) {
  static const ScenarioStatistics none;
  const auto found = summary.stats.find(name);
  return found == summary.stats.end() ? none : found->second;
}

// The thesis's column beside a metric's in compare.md: its heading, and
// its value of a drawing; null when the thesis has none for that metric.
const char* thesisHeading(const MetricInfo& metric) {
  const std::string name = metric.name;
  return name == "match_expected_planned" ? "thesis exp/planned"
         : name == "match_expected_drawn" ? "thesis exp/drawn"
                                          : nullptr;
}
const std::string& thesisValue(const MetricInfo& metric, const ThesisMatchValues& values) {
  return std::string(metric.name) == "match_expected_planned" ? values.expected_planned
                                                              : values.expected_drawn;
}

// One row of the tables: a scenario and its rank among the controllers of
// its drawing (1 the best score).
struct RankedRow {
  std::string name;
  int rank = 0;
};

// The scenarios as the tables show them: the drawings in the order first
// given, each drawing's controllers best score first.
std::vector<RankedRow> rankedRows(const CompareSummary& summary) {
  std::vector<std::string> drawings;
  std::map<std::string, std::vector<std::string>> of_drawing;
  for (const std::string& name : summary.names) {
    const std::string drawing = drawingOf(name, controllerOf(summary, name));
    if (!of_drawing.count(drawing)) drawings.push_back(drawing);
    of_drawing[drawing].push_back(name);
  }
  std::vector<RankedRow> rows;
  for (const std::string& drawing : drawings) {
    int rank = 0;
    for (const std::string& name : rankedByScore(of_drawing[drawing], summary.stats))
      rows.push_back({name, ++rank});
  }
  return rows;
}

// The score of a run from its metrics.json, "" when it has none to read.
std::string runScoreText(const CompareJob& job) {
  if (!job.drew()) return "";
  std::ifstream in(job.out + "/metrics.json");
  nlohmann::json m;
  try {
    in >> m;
  } catch (const std::exception&) {
    return "";
  }
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", drawingScore(m));
  return text;
}

}  // namespace

std::string compareMarkdown(const CompareSummary& summary) {
  const std::vector<const MetricInfo*> compared = comparedMetrics();
  std::ostringstream md;
  md << "# Controller comparison\n\n"
     << summary.runs << " run(s) per scenario, seeds from each scenario's own, mean ± std. Each "
     << "drawing's controllers are ranked by their runs' mean score:\n\n    " << kDrawingScoreFormula
     << "\n\n"
     << "Match values (matchShapes I1, lower is better) as the thesis's Tables 4 and 5, the thesis's "
        "published values beside them; they rank nothing, being blind to scale and position (a broken "
        "drawing can match best).\n\n";
  std::string header = "| drawing | controller | rank | score |", rule = "|---|---|---|---|";
  for (const MetricInfo* metric : compared) {
    if (!*metric->compare_heading) continue;
    header += std::string(" ") + metric->compare_heading + " |";
    rule += "---|";
    if (const char* thesis = thesisHeading(*metric)) {
      header += std::string(" ") + thesis + " |";
      rule += "---|";
    }
  }
  md << header << "\n" << rule << "\n";
  for (const RankedRow& row : rankedRows(summary)) {
    const std::string& name = row.name;
    const std::string controller = controllerOf(summary, name), drawing = drawingOf(name, controller);
    const ThesisMatchValues thesis = thesisMatchValues(drawing, controller);
    const ScenarioStatistics& s = statsOf(summary, name);
    md << "| " << mdField(drawing) << " | " << controller << " | " << row.rank << " | " << s.score.text(3)
       << " |";
    for (const MetricInfo* metric : compared) {
      if (!*metric->compare_heading) continue;
      md << " " << s[metric->name].text(metric->compare_precision) << " |";
      if (thesisHeading(*metric)) md << " " << thesisValue(*metric, thesis) << " |";
    }
    md << "\n";
  }
  md << "\nControllers ranked by their score over every run of every drawing they drew:\n\n"
     << "| rank | controller | score | drawings |\n|---|---|---|---|\n";
  int rank = 0;
  for (const ControllerScore& c : controllersByScore(summary.names, summary.controller_of, summary.stats))
    md << "| " << ++rank << " | " << c.controller << " | " << c.score.text(3) << " | " << c.scenarios
       << " |\n";
  char seconds[64];
  std::snprintf(seconds, sizeof seconds, "%.0f", summary.seconds);
  md << "\n"
     << summary.jobs_run.size() << " runs with " << summary.jobs << " jobs in " << seconds << " s; "
     << summary.failed.size() << " failed, " << summary.missed.size() << " missed their bounds.\n";
  for (size_t i : summary.failed) {
    const CompareJob& job = summary.jobs_run[i];
    md << "- failed: " << mdField(job.name) << " run " << job.run + 1 << " (seed " << job.seed
       << "): " << jobStatus(job) << "; its log: " << job.relative << "/task.log\n";
  }
  for (size_t i : summary.missed) {
    const CompareJob& job = summary.jobs_run[i];
    md << "- bounds missed: " << mdField(job.name) << " run " << job.run + 1 << " (seed " << job.seed
       << "): " << job.relative << "/out/metrics.json\n";
  }
  return md.str();
}

std::string compareCsv(const CompareSummary& summary) {
  const std::vector<const MetricInfo*> compared = comparedMetrics();
  std::ostringstream csv;
  csv << "scenario,drawing,controller,runs,rank,score_mean,score_std";
  for (const MetricInfo* metric : compared) csv << "," << metric->name << "_mean," << metric->name << "_std";
  csv << "\n";
  for (const RankedRow& row : rankedRows(summary)) {
    const std::string& name = row.name;
    const std::string controller = controllerOf(summary, name);
    const ScenarioStatistics& s = statsOf(summary, name);
    csv << csvField(name) << "," << csvField(drawingOf(name, controller)) << "," << controller << ","
        << s.score.values.size() << "," << row.rank << "," << s.score.mean() << "," << s.score.stddev();
    for (const MetricInfo* metric : compared)
      csv << "," << s[metric->name].mean() << "," << s[metric->name].stddev();
    csv << "\n";
  }
  return csv.str();
}

std::string compareHtml(const CompareSummary& summary) {
  std::ostringstream html;
  html << "<!DOCTYPE html><html><head><meta charset='utf-8'><title>Controller comparison</title><style>"
          "body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}td,th{border:1px solid #ccc;"
          "padding:4px;vertical-align:top}img{width:260px}.bad{color:#b00}</style></head><body>"
          "<h1>Controller comparison</h1><p>Drawn pictures (front view, thresholded) of each run, each "
          "drawing's controllers best score first; see compare.md for the numbers. The score:</p><pre>"
       << htmlEscape(kDrawingScoreFormula) << "</pre><table>";
  for (const RankedRow& row : rankedRows(summary)) {
    const std::string& name = row.name;
    html << "<tr><th>" << htmlEscape(name) << "<br>rank " << row.rank << ", score "
         << htmlEscape(statsOf(summary, name).score.text(3)) << "</th>";
    for (const CompareJob& job : summary.jobs_run) {
      if (job.name != name) continue;
      const std::string run = job.relative + "/out";
      const std::string status = jobStatus(job);
      html << "<td><a href='" << htmlEscape(run) << "/report.html'><img src='" << htmlEscape(run)
           << "/drawn.png' alt='no picture'></a><br>run " << job.run + 1 << ": "
           << (status == "passed" ? "" : "<span class='bad'>") << htmlEscape(status)
           << (status == "passed" ? "" : "</span>");
      const std::string score = runScoreText(job);
      if (!score.empty()) html << ", score " << score;
      html << "</td>";
    }
    html << "</tr>";
  }
  html << "</table></body></html>\n";
  return html.str();
}

}  // namespace baxter
