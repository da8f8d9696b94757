// The gnuplot script of a drawing's plots (the thesis's figures 22, 23, 24
// and 34), over plot_data.csv: the log's columns that the plots draw, in
// the log's order (report/run_log.h), at most a point per pixel across.
#pragma once

#include <string>
#include <vector>

#include "control/force_band.h"

namespace baxter {

// The plots' file names, in the report's order.
inline constexpr const char* kPlotFiles[] = {"plot_joints.png", "plot_forces.png", "plot_height.png",
                                             "plot_torques.png"};

// The columns of plot_data.csv, each one of the log's, in the log's order.
const std::vector<std::string>& plotColumns();

// The number of a column of plot_data.csv as gnuplot counts them (the first
// is 1); throws std::logic_error naming one the plots do not draw.
int plotColumnNumber(const std::string& name);

// The script (plots.gp), the pen force band shaded on the force plot.
std::string plotScript(const ForceBand& band);

}  // namespace baxter
