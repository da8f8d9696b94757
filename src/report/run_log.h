// The log of a drawing as CSV (log.csv, plot_data.csv): one list of
// columns, which the plots take their column numbers from.
#pragma once

#include <Eigen/Geometry>
#include <charconv>
#include <functional>
#include <string>
#include <vector>

#include "session/drawing_session.h"

namespace baxter {

// One column of the log: its name in the header, its value in a tick (oMr:
// the robot base in the believed sheet frame), and how the value is
// written (std::to_chars, the same text as printf's %.6g, %.4f, %.0f).
struct LogColumn {
  std::string name;
  std::function<double(const SessionTick& tick, const Eigen::Isometry3d& oMr)> value;
  std::chars_format format = std::chars_format::general;
  int precision = 6;
};

// The columns of log.csv, in order.
const std::vector<LogColumn>& logColumns();

// The number of a column as gnuplot counts them (the first is 1); throws
// std::logic_error naming a column the log does not have.
int logColumnNumber(const std::string& name);

// Writes every stride-th tick of the log as CSV, the sheet at rMo, with
// every column or only the named ones (in the log's order); throws naming
// the file that cannot be written.
void writeLogCsv(const std::string& path, const std::vector<SessionTick>& log, const Eigen::Isometry3d& rMo,
                 size_t stride = 1, const std::vector<std::string>& only = {});

}  // namespace baxter
