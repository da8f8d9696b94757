#include "sweep/sweep_results.h"

#include <sqlite3.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <stdexcept>

#include "io/child_process.h"
#include "io/result_folder.h"
#include "io/text_file.h"
#include "report/drawing_score.h"
#include "report/report_html.h"

namespace baxter {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool drew(const SweepRunResult& r) {
  return r.status == sweep_status::kPassed || r.status == sweep_status::kFailedBounds;
}

double runScore(const SweepRunResult& r) {
  return drew(r) && r.metrics.is_object() ? drawingScore(r.metrics) : kNaN;
}

double metricOf(const SweepRunResult& r, const std::string& name) {
  if (name == "score") return runScore(r);
  if (!r.metrics.is_object() || !r.metrics.contains(name)) return kNaN;
  const nlohmann::json& v = r.metrics[name];
  if (v.is_number()) return v.get<double>();
  if (v.is_boolean()) return v.get<bool>() ? 1.0 : 0.0;
  return kNaN;
}

// A varied field's value as written into the plan, as a number; NaN when
// it is not one (a controller's name).
double numberOf(const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  return !text.empty() && end && *end == '\0' && std::isfinite(value) ? value : kNaN;
}

std::string number(double value, int precision = 3) {
  if (!std::isfinite(value)) return "n/a";
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", precision, value);
  return text;
}

// Quartiles by linear interpolation (the finite values only).
struct Quartiles {
  int n = 0;
  double min = kNaN, q1 = kNaN, median = kNaN, q3 = kNaN, max = kNaN;
};

Quartiles quartiles(std::vector<double> values) {
  values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
               values.end());
  Quartiles q;
  q.n = static_cast<int>(values.size());
  if (values.empty()) return q;
  std::sort(values.begin(), values.end());
  auto at = [&](double p) {
    const double position = p * static_cast<double>(values.size() - 1);
    const size_t below = static_cast<size_t>(std::floor(position));
    const size_t above = std::min(values.size() - 1, below + 1);
    return values[below] + (values[above] - values[below]) * (position - static_cast<double>(below));
  };
  q.min = values.front();
  q.q1 = at(0.25);
  q.median = at(0.5);
  q.q3 = at(0.75);
  q.max = values.back();
  return q;
}

std::vector<double> ranks(const std::vector<double>& x) {
  std::vector<size_t> order(x.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return x[a] < x[b]; });
  std::vector<double> r(x.size());
  for (size_t i = 0; i < order.size();) {
    size_t j = i;
    while (j + 1 < order.size() && x[order[j + 1]] == x[order[i]]) ++j;
    const double mean_rank = 0.5 * static_cast<double>(i + j) + 1.0;
    for (size_t k = i; k <= j; ++k) r[order[k]] = mean_rank;
    i = j + 1;
  }
  return r;
}

class Database {
 public:
  explicit Database(const std::string& path) : path_(path) {
    if (sqlite3_open(path.c_str(), &db_) != SQLITE_OK) fail("cannot open it");
  }
  ~Database() { sqlite3_close(db_); }
  void exec(const std::string& sql) {
    char* error = nullptr;
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
      const std::string message = error ? error : "unknown error";
      sqlite3_free(error);
      throw std::runtime_error(path_ + ": " + message + " (in: " + sql.substr(0, 120) + ")");
    }
  }
  sqlite3_stmt* prepare(const std::string& sql) {
    sqlite3_stmt* statement = nullptr;
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &statement, nullptr) != SQLITE_OK) fail("cannot prepare");
    return statement;
  }
  [[noreturn]] void fail(const std::string& what) {
    throw std::runtime_error(path_ + ": " + what + " (" + (db_ ? sqlite3_errmsg(db_) : "no memory") + ")");
  }

 private:
  std::string path_;
  sqlite3* db_ = nullptr;
};

std::string quoted(const std::string& name) {
  std::string out = "\"";
  for (char c : name) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

std::string sweepRunFolder(const std::string& sweep_dir, int index) {
  char name[16];
  std::snprintf(name, sizeof name, "%06d", index);
  return (fs::path(sweep_dir) / "runs" / name).string();
}

nlohmann::json sweepRunResultJson(const SweepRunResult& r) {
  nlohmann::json j;
  j["index"] = r.index;
  j["hash"] = r.hash;
  j["status"] = r.status;
  j["message"] = r.message;
  j["host"] = r.host;
  j["wall_time_s"] = r.wall_time_s;
  j["metrics"] = r.metrics;
  return j;
}

SweepRunResult readSweepRunResult(const std::string& path) {
  SweepRunResult r;
  std::ifstream in(path);
  if (!in) return r;
  try {
    nlohmann::json j;
    in >> j;
    r.index = j.at("index").get<int>();
    r.hash = j.at("hash").get<std::string>();
    r.status = j.at("status").get<std::string>();
    r.message = j.value("message", std::string());
    r.host = j.value("host", std::string());
    r.wall_time_s = j.value("wall_time_s", 0.0);
    r.metrics = j.value("metrics", nlohmann::json());
  } catch (const std::exception&) {
    return SweepRunResult{};
  }
  return r;
}

SweepRunResult readSweepRunResult(const std::string& sweep_dir, int index, const std::string& hash) {
  SweepRunResult r = readSweepRunResult(sweepRunFolder(sweep_dir, index) + "/result.json");
  if (r.index != index || r.hash != hash) {
    r = SweepRunResult{};
    r.index = index;
  }
  return r;
}

void writeSweepRunResult(const std::string& sweep_dir, const SweepRunResult& result) {
  writeTextFileAtomically(sweepRunFolder(sweep_dir, result.index) + "/result.json",
                          sweepRunResultJson(result).dump(1) + "\n");
}

bool sweepRunWanted(const SweepRunResult& r, const std::string& hash, bool retry_failed) {
  if (r.status == sweep_status::kNotRun || r.status == sweep_status::kInterrupted) return true;
  if (r.hash != hash) return true;
  if (r.status == sweep_status::kPassed) return false;
  return retry_failed;  // an error or a missed bound: the same again unless asked
}

SweepCollection collectSweep(const std::string& sweep_dir) {
  SweepCollection c;
  const std::string plan_path = (fs::path(sweep_dir) / "sweep.json").string();
  try {
    c.plan = nlohmann::json::parse(readTextFile(plan_path, "sweep plan"));
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(plan_path + ": not a sweep plan (" + e.what() + ")");
  }
  if (!c.plan.contains("runs") || !c.plan["runs"].is_array())
    throw std::runtime_error(plan_path + ": not a sweep plan (no runs)");
  for (const nlohmann::json& run : c.plan["runs"]) {
    c.results.push_back(
        readSweepRunResult(sweep_dir, run.value("index", -1), run.value("hash", std::string())));
  }
  return c;
}

std::string sweepStatusLine(const SweepCollection& c) {
  const char* kOrder[] = {sweep_status::kPassed, sweep_status::kFailedBounds, sweep_status::kError,
                          sweep_status::kInterrupted, sweep_status::kNotRun};
  std::map<std::string, int> counts;
  for (const SweepRunResult& r : c.results) ++counts[r.status];
  std::string line = std::to_string(c.results.size()) + " runs:";
  bool first = true;
  for (const char* status : kOrder) {
    if (!counts[status]) continue;
    line += std::string(first ? " " : ", ") + std::to_string(counts[status]) + " " + status;
    first = false;
  }
  return line;
}

const std::vector<std::string>& sweepMainMetrics() {
  static const std::vector<std::string> kMetrics = {"score",
                                                    "truth_coverage",
                                                    "truth_chamfer_mm",
                                                    "truth_spurious_ink",
                                                    "max_pen_force_n",
                                                    "pen_force_in_band_fraction_truth",
                                                    "pen_force_estimate_rms_error_n",
                                                    "chamfer_mm",
                                                    "coverage"};
  return kMetrics;
}

void writeSweepDatabase(const SweepCollection& c, const std::string& path) {
  const std::string partial = path + ".partial-" + std::to_string(getpid());
  std::error_code error;
  fs::remove(partial, error);
  try {
    Database db(partial);
    db.exec("PRAGMA journal_mode=OFF; PRAGMA synchronous=OFF;");
    std::vector<std::string> fields;  // the varied ones
    nlohmann::json axes = nlohmann::json::array();
    for (const char* kind : {"grid_axes", "random_axes"}) {
      for (const nlohmann::json& field : c.plan.value(kind, nlohmann::json::array())) {
        fields.push_back(field.get<std::string>());
        axes.push_back({field.get<std::string>(), kind == std::string("grid_axes") ? "grid" : "random"});
      }
    }
    const std::vector<std::string> fixed = {"run",  "group_label", "base",    "draw", "seed",
                                            "hash", "status",      "message", "host", "task_wall_time_s",
                                            "score"};
    std::set<std::string> taken(fixed.begin(), fixed.end());
    for (const std::string& f : fields) taken.insert(f);
    // Every metric that is a number or a truth value in any run, in the
    // order first met; a name already taken gets "metric_" before it.
    std::vector<std::pair<std::string, std::string>> metric_columns;  // metric, column
    std::set<std::string> seen;
    for (const SweepRunResult& r : c.results) {
      if (!r.metrics.is_object()) continue;
      for (auto it = r.metrics.begin(); it != r.metrics.end(); ++it) {
        if (!(it->is_number() || it->is_boolean()) || !seen.insert(it.key()).second) continue;
        const std::string column = taken.count(it.key()) ? "metric_" + it.key() : it.key();
        taken.insert(column);
        metric_columns.emplace_back(it.key(), column);
      }
    }
    std::string create =
        "CREATE TABLE runs (run INTEGER PRIMARY KEY, group_label TEXT, base TEXT, draw INTEGER, seed "
        "INTEGER, hash TEXT, status TEXT, message TEXT, host TEXT, task_wall_time_s REAL, score REAL";
    for (const std::string& f : fields) create += ", " + quoted(f);
    for (const auto& [metric, column] : metric_columns) create += ", " + quoted(column) + " REAL";
    db.exec(create + ");");
    db.exec("CREATE TABLE axes (field TEXT PRIMARY KEY, kind TEXT);");
    db.exec("CREATE TABLE sweep (key TEXT PRIMARY KEY, value TEXT);");
    db.exec("BEGIN;");
    {
      sqlite3_stmt* s = db.prepare("INSERT INTO axes VALUES (?, ?);");
      for (const nlohmann::json& a : axes) {
        sqlite3_bind_text(s, 1, a[0].get<std::string>().c_str(), -1, SQLITE_TRANSIENT);
        sqlite3_bind_text(s, 2, a[1].get<std::string>().c_str(), -1, SQLITE_TRANSIENT);
        if (sqlite3_step(s) != SQLITE_DONE) db.fail("cannot write the axes");
        sqlite3_reset(s);
      }
      sqlite3_finalize(s);
      s = db.prepare("INSERT INTO sweep VALUES (?, ?);");
      for (const char* key : {"name", "description", "file", "seed", "draws"}) {
        const nlohmann::json& v = c.plan.value(key, nlohmann::json());
        const std::string text = v.is_string() ? v.get<std::string>() : v.dump();
        sqlite3_bind_text(s, 1, key, -1, SQLITE_STATIC);
        sqlite3_bind_text(s, 2, text.c_str(), -1, SQLITE_TRANSIENT);
        if (sqlite3_step(s) != SQLITE_DONE) db.fail("cannot write the sweep's fields");
        sqlite3_reset(s);
      }
      sqlite3_finalize(s);
    }
    std::string insert = "INSERT INTO runs VALUES (?";
    const size_t columns = fixed.size() + fields.size() + metric_columns.size();
    for (size_t i = 1; i < columns; ++i) insert += ", ?";
    sqlite3_stmt* s = db.prepare(insert + ");");
    const nlohmann::json& groups = c.plan["groups"];
    for (size_t i = 0; i < c.results.size(); ++i) {
      const SweepRunResult& r = c.results[i];
      const nlohmann::json& run = c.plan["runs"][i];
      int k = 1;
      auto text = [&](const std::string& value) {
        sqlite3_bind_text(s, k++, value.c_str(), -1, SQLITE_TRANSIENT);
      };
      auto real = [&](double value) {
        if (std::isfinite(value))
          sqlite3_bind_double(s, k++, value);
        else
          sqlite3_bind_null(s, k++);
      };
      sqlite3_bind_int64(s, k++, run.value("index", 0));
      const int group = run.value("group", 0);
      text(groups.is_array() && group < static_cast<int>(groups.size()) ? groups[group].value("label", "")
                                                                        : "");
      text(run.value("base", std::string()));
      sqlite3_bind_int64(s, k++, run.value("draw", 0));
      sqlite3_bind_int64(s, k++, run.value("seed", std::int64_t{0}));
      text(run.value("hash", std::string()));
      text(r.status);
      text(r.message);
      text(r.host);
      if (r.status == sweep_status::kNotRun)
        sqlite3_bind_null(s, k++);
      else
        real(r.wall_time_s);
      real(runScore(r));
      for (const std::string& f : fields) {
        const nlohmann::json& values = run.value("values", nlohmann::json::object());
        const std::string value = values.value(f, std::string());
        // A number as a number, so that SQL compares it as one.
        const double as_number = numberOf(value);
        if (std::isfinite(as_number))
          sqlite3_bind_double(s, k++, as_number);
        else
          text(value);
      }
      for (const auto& [metric, column] : metric_columns) real(metricOf(r, metric));
      if (sqlite3_step(s) != SQLITE_DONE) db.fail("cannot write run " + std::to_string(i));
      sqlite3_reset(s);
      sqlite3_clear_bindings(s);
    }
    sqlite3_finalize(s);
    db.exec("COMMIT;");
    db.exec("CREATE INDEX runs_by_group ON runs (group_label, status);");
  } catch (...) {
    fs::remove(partial, error);
    throw;
  }
  fs::rename(partial, path, error);
  if (error) {
    fs::remove(partial, error);
    throw std::runtime_error(path + ": cannot put the database in place (" + error.message() + ")");
  }
}

double rankCorrelation(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<double> a, b;
  for (size_t i = 0; i < x.size() && i < y.size(); ++i) {
    if (std::isfinite(x[i]) && std::isfinite(y[i])) {
      a.push_back(x[i]);
      b.push_back(y[i]);
    }
  }
  if (a.size() < 3) return kNaN;
  const std::vector<double> ra = ranks(a), rb = ranks(b);
  const double n = static_cast<double>(a.size());
  const double mean = (n + 1.0) / 2.0;
  double sab = 0, saa = 0, sbb = 0;
  for (size_t i = 0; i < ra.size(); ++i) {
    sab += (ra[i] - mean) * (rb[i] - mean);
    saa += (ra[i] - mean) * (ra[i] - mean);
    sbb += (rb[i] - mean) * (rb[i] - mean);
  }
  if (saa <= 0 || sbb <= 0) return kNaN;
  return sab / std::sqrt(saa * sbb);
}

std::string writeSweepReport(const SweepCollection& c, const std::string& sweep_dir) {
  const fs::path dir(sweep_dir);
  const nlohmann::json& plan = c.plan;
  const nlohmann::json& groups = plan["groups"];
  const size_t group_count = groups.is_array() ? groups.size() : 0;
  std::vector<std::vector<size_t>> members(group_count);
  for (size_t i = 0; i < c.results.size(); ++i) {
    const size_t g = plan["runs"][i].value("group", 0);
    if (g < group_count) members[g].push_back(i);
  }
  // The metrics some run has.
  std::vector<std::string> metrics;
  for (const std::string& m : sweepMainMetrics()) {
    for (const SweepRunResult& r : c.results) {
      if (std::isfinite(metricOf(r, m))) {
        metrics.push_back(m);
        break;
      }
    }
  }

  // Box plots: one data file, one gnuplot script, a picture per metric.
  std::ostringstream data, script;
  data << "# group";
  for (const std::string& m : metrics) data << " " << m << "_min q1 median q3 max";
  data << "\n";
  for (size_t g = 0; g < group_count; ++g) {
    data << g + 1;
    for (const std::string& m : metrics) {
      std::vector<double> values;
      for (size_t i : members[g]) values.push_back(metricOf(c.results[i], m));
      const Quartiles q = quartiles(values);
      for (double v : {q.min, q.q1, q.median, q.q3, q.max})
        data << " " << (std::isfinite(v) ? number(v, 6) : "NaN");
    }
    data << "\n";
  }
  writeTextFileAtomically((dir / "sweep_boxes.dat").string(), data.str());
  const int width = std::max(640, std::min(2400, static_cast<int>(120 + 70 * group_count)));
  script << "# The sweep's box plots (sweep.html): for each group the smallest value, the quartiles and the\n"
            "# largest, from sweep_boxes.dat.\n"
         << "set terminal pngcairo noenhanced size " << width
         << ",360 font 'sans,10'\nset datafile missing 'NaN'\n"
         << "set style fill solid 0.3\nset boxwidth 0.5\nset grid ytics\nset key off\nset xrange [0.3:"
         << group_count + 0.7 << "]\nset xtics 1\nset xlabel 'group'\n";
  for (size_t k = 0; k < metrics.size(); ++k) {
    const int base = 2 + static_cast<int>(k) * 5;
    script << "set output 'sweep_" << metrics[k] << ".png'\nset title '" << metrics[k] << "'\n"
           << "plot 'sweep_boxes.dat' using 1:" << base + 1 << ":" << base << ":" << base + 4 << ":"
           << base + 3 << " with candlesticks lt 3 whiskerbars, '' using 1:" << base + 2 << ":" << base + 2
           << ":" << base + 2 << ":" << base + 2 << " with candlesticks lt -1 lw 2\n";
  }
  writeTextFileAtomically((dir / "sweep_plots.gp").string(), script.str());
  std::string plots_note;
  ChildSpec gnuplot;
  gnuplot.argv = {"gnuplot", "sweep_plots.gp"};
  gnuplot.working_dir = dir.string();
  gnuplot.stdout_path = (dir / "sweep_plots.log").string();
  gnuplot.stderr_path = "=stdout";
  if (!metrics.empty()) {
    const ChildExit plotted = runChild(gnuplot);
    if (!plotted.started)
      plots_note = "gnuplot was not found (Debian package gnuplot-nox): no box plots";
    else if (!plotted.succeeded())
      plots_note = "gnuplot failed (" + plotted.describe() + ", see sweep_plots.log): no box plots";
  }

  // Which random axis matters: rank correlation with the score and with
  // failing, over every run that ended.
  struct Importance {
    std::string field;
    double with_score = kNaN, with_failure = kNaN;
  };
  std::vector<Importance> importance;
  for (const nlohmann::json& field : plan.value("random_axes", nlohmann::json::array())) {
    Importance imp;
    imp.field = field.get<std::string>();
    std::vector<double> x, score, failed;
    for (size_t i = 0; i < c.results.size(); ++i) {
      const SweepRunResult& r = c.results[i];
      if (r.status == sweep_status::kNotRun || r.status == sweep_status::kInterrupted) continue;
      const std::string text = plan["runs"][i].value("values", nlohmann::json::object()).value(imp.field, "");
      x.push_back(numberOf(text));
      score.push_back(runScore(r));
      failed.push_back(r.status == sweep_status::kPassed ? 0.0 : 1.0);
    }
    imp.with_score = rankCorrelation(x, score);
    imp.with_failure = rankCorrelation(x, failed);
    importance.push_back(imp);
  }
  std::sort(importance.begin(), importance.end(), [](const Importance& a, const Importance& b) {
    const double fa = std::isfinite(a.with_failure) ? std::abs(a.with_failure) : -1;
    const double fb = std::isfinite(b.with_failure) ? std::abs(b.with_failure) : -1;
    if (fa != fb) return fa > fb;
    const double sa = std::isfinite(a.with_score) ? std::abs(a.with_score) : -1;
    const double sb = std::isfinite(b.with_score) ? std::abs(b.with_score) : -1;
    return sa > sb;
  });

  std::ostringstream h;
  const std::string name = plan.value("name", std::string("sweep"));
  h << "<!DOCTYPE html>\n<html><head><meta charset='utf-8'><title>" << htmlEscape(name)
    << " (sweep)</title>\n"
    << "<style>body{font-family:sans-serif;margin:2em;max-width:1500px}table{border-collapse:collapse;margin:"
       "0.5em 0}td,th{border:1px solid #ccc;padding:3px 8px;text-align:left;vertical-align:top}"
       "img.plot{max-width:100%}img.run{width:220px;border:1px solid #ccc}.bad{color:#b00}</style></head>"
       "<body>\n";
  h << "<h1>Sweep " << htmlEscape(name) << "</h1>\n";
  if (!plan.value("description", std::string()).empty())
    h << "<p>" << htmlEscape(plan.value("description", std::string())) << "</p>\n";
  h << "<p>" << htmlEscape(plan.value("file", std::string())) << ": master seed " << plan.value("seed", 0)
    << ", " << plan.value("draws", 1) << " draws per group, " << group_count << " groups. "
    << htmlEscape(sweepStatusLine(c)) << ". Every row of results.sqlite is one run; each run's folder "
    << "(runs/NNNNNN) holds the scenario that reproduces it alone.</p>\n";
  h << "<p>Score: " << htmlEscape(kDrawingScoreFormula) << ".</p>\n";

  h << "<h2>Groups</h2>\n<table><tr><th>group</th><th>label</th><th>runs</th><th>passed</th><th>failed "
       "bounds</th><th>errors</th><th>not run</th><th>pass rate</th>";
  for (const std::string& m : metrics) h << "<th>" << htmlEscape(m) << "<br>median [q1, q3]</th>";
  h << "</tr>\n";
  for (size_t g = 0; g < group_count; ++g) {
    std::map<std::string, int> counts;
    for (size_t i : members[g]) ++counts[c.results[i].status];
    const int ended = static_cast<int>(members[g].size()) - counts[sweep_status::kNotRun] -
                      counts[sweep_status::kInterrupted];
    h << "<tr><td>" << g + 1 << "</td><td>" << htmlEscape(groups[g].value("label", std::string()))
      << "</td><td>" << members[g].size() << "</td><td>" << counts[sweep_status::kPassed] << "</td><td>"
      << counts[sweep_status::kFailedBounds] << "</td><td>" << counts[sweep_status::kError] << "</td><td>"
      << counts[sweep_status::kNotRun] + counts[sweep_status::kInterrupted] << "</td><td>"
      << (ended > 0 ? number(static_cast<double>(counts[sweep_status::kPassed]) / ended, 2) : "n/a")
      << "</td>";
    for (const std::string& m : metrics) {
      std::vector<double> values;
      for (size_t i : members[g]) values.push_back(metricOf(c.results[i], m));
      const Quartiles q = quartiles(values);
      h << "<td>" << number(q.median) << " [" << number(q.q1) << ", " << number(q.q3) << "]</td>";
    }
    h << "</tr>\n";
  }
  h << "</table>\n";

  h << "<h2>Distributions</h2>\n";
  if (!plots_note.empty()) h << "<p class='bad'>" << htmlEscape(plots_note) << "</p>\n";
  h << "<p>Each box spans the group's quartiles, the bar its median, the whiskers its smallest and largest "
       "value (runs that drew).</p>\n";
  for (const std::string& m : metrics)
    h << "<p><img class='plot' src='sweep_" << m << ".png' alt='" << m << "'></p>\n";

  h << "<h2>Which random axis matters</h2>\n";
  if (importance.empty()) {
    h << "<p>The sweep has no random axes.</p>\n";
  } else {
    h << "<p>Spearman's rank correlation of each axis's value with failing (1 for a run that did not pass) "
         "and with the score, over every run that ended; the axes with the strongest tie to failure "
         "first.</p>\n<table><tr><th>field</th><th>with failing</th><th>with the score</th></tr>\n";
    for (const Importance& imp : importance)
      h << "<tr><td>" << htmlEscape(imp.field) << "</td><td>" << number(imp.with_failure, 2) << "</td><td>"
        << number(imp.with_score, 2) << "</td></tr>\n";
    h << "</table>\n";
  }

  h << "<h2>The worst runs of each group</h2>\n";
  for (size_t g = 0; g < group_count; ++g) {
    std::vector<size_t> order = members[g];
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
      const double sa = runScore(c.results[a]), sb = runScore(c.results[b]);
      const double ka = std::isfinite(sa) ? sa : -1e9, kb = std::isfinite(sb) ? sb : -1e9;
      return ka < kb;
    });
    if (order.size() > 3) order.resize(3);
    h << "<h3>" << g + 1 << ". " << htmlEscape(groups[g].value("label", std::string()))
      << "</h3>\n<table><tr>";
    for (size_t i : order) {
      const SweepRunResult& r = c.results[i];
      const std::string folder = sweepRunFolder("", static_cast<int>(i));  // runs/NNNNNN
      const fs::path drawn = dir / folder / "out" / "drawn.png";
      std::error_code error;
      h << "<td>run " << i << " (seed " << plan["runs"][i].value("seed", 0) << ")<br>";
      if (fs::exists(drawn, error))
        h << "<a href='" << folder << "/out/report.html'><img class='run' src='" << folder
          << "/out/drawn.png' alt='run " << i << "'></a><br>";
      h << "<span" << (r.status == sweep_status::kPassed ? "" : " class='bad'") << ">" << htmlEscape(r.status)
        << "</span>, score " << number(runScore(r), 2);
      if (!r.message.empty()) h << "<br>" << htmlEscape(r.message.substr(0, 300));
      const nlohmann::json values = plan["runs"][i].value("values", nlohmann::json::object());
      for (auto it = values.begin(); it != values.end(); ++it)
        h << "<br>" << htmlEscape(it.key()) << " = " << htmlEscape(it.value().get<std::string>());
      h << "</td>";
    }
    h << "</tr></table>\n";
  }
  h << "</body></html>\n";
  writeTextFileAtomically((dir / "sweep.html").string(), h.str());
  return plots_note;
}

int trimSweepRuns(const SweepCollection& c, const std::string& sweep_dir, int keep, std::uintmax_t budget) {
  const nlohmann::json& plan = c.plan;
  std::map<int, std::vector<size_t>> members;
  for (size_t i = 0; i < c.results.size(); ++i) members[plan["runs"][i].value("group", 0)].push_back(i);
  std::set<size_t> kept;
  for (auto& [group, runs] : members) {
    std::vector<size_t> drawn;
    for (size_t i : runs) {
      if (c.results[i].status == sweep_status::kPassed)
        drawn.push_back(i);
      else
        kept.insert(i);  // failed in any way: its pictures are the evidence
    }
    std::stable_sort(drawn.begin(), drawn.end(),
                     [&](size_t a, size_t b) { return runScore(c.results[a]) < runScore(c.results[b]); });
    for (size_t k = 0; k < drawn.size() && static_cast<int>(k) < keep; ++k) {
      kept.insert(drawn[k]);
      kept.insert(drawn[drawn.size() - 1 - k]);
    }
  }
  auto folderSize = [](const fs::path& folder) {
    std::uintmax_t total = 0;
    std::error_code error;
    for (fs::recursive_directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
      if (it->is_regular_file(error)) total += it->file_size(error);
    }
    return total;
  };
  std::vector<std::pair<std::uintmax_t, size_t>> candidates;
  std::uintmax_t total = 0;
  for (size_t i = 0; i < c.results.size(); ++i) {
    const std::uintmax_t size = folderSize(sweepRunFolder(sweep_dir, static_cast<int>(i)));
    total += size;
    if (!kept.count(i)) candidates.emplace_back(size, i);
  }
  std::sort(candidates.rbegin(), candidates.rend());
  int trimmed = 0;
  for (const auto& [size, i] : candidates) {
    if (total <= budget) break;
    const fs::path out = fs::path(sweepRunFolder(sweep_dir, static_cast<int>(i))) / "out";
    std::error_code error;
    std::uintmax_t removed = 0;
    for (fs::directory_iterator it(out, error), end; !error && it != end; it.increment(error)) {
      const std::string file = it->path().filename().string();
      const std::string ext = it->path().extension().string();
      // What reproduces and judges the run stays: its metrics, scenario,
      // report and the drawn picture.
      if (file == "metrics.json" || file == "scenario.yaml" || file == "report.html" || file == "drawn.png" ||
          file == kResultMarker)
        continue;
      if (ext == ".png" || ext == ".csv" || ext == ".log" || ext == ".dat" || ext == ".svg" || ext == ".gp") {
        const std::uintmax_t bytes = it->file_size(error);
        if (fs::remove(it->path(), error)) removed += bytes;
      }
    }
    if (removed > 0) {
      total -= std::min(total, removed);
      ++trimmed;
    }
  }
  return trimmed;
}

}  // namespace baxter
