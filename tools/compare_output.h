// compare's outputs: compare.md (the table people read, each drawing's
// controllers ranked by score, the thesis's match values beside the twin's),
// compare.csv (the rank, the score's and every compared metric's mean and
// std) and compare.html (the drawn pictures in a grid, each run's score).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "compare_pool.h"
#include "report/compare_statistics.h"

namespace baxter {

// Everything the outputs show.
struct CompareSummary {
  int runs = 0;  // per scenario
  int jobs = 0;  // at once
  double seconds = 0.0;
  std::vector<std::string> names;                    // the scenarios, in the order given
  std::map<std::string, std::string> controller_of;  // scenario name -> controller name
  std::map<std::string, ScenarioStatistics> stats;   // scenario name -> its runs' figures
  std::vector<CompareJob> jobs_run;                  // every run, in the order started
  std::vector<size_t> failed, missed;                // indices into jobs_run
};

std::string compareMarkdown(const CompareSummary& summary);
std::string compareCsv(const CompareSummary& summary);
std::string compareHtml(const CompareSummary& summary);

}  // namespace baxter
