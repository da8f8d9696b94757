// The gnuplot script of a drawing's plots (the thesis's figures 22, 23, 24
// and 34), over plot_data.csv; its column numbers come from the log's one
// list of columns (report/run_log.h).
#pragma once

#include <string>

#include "control/force_band.h"

namespace baxter {

// The plots' file names, in the report's order.
inline constexpr const char* kPlotFiles[] = {"plot_joints.png", "plot_forces.png", "plot_height.png",
                                             "plot_torques.png"};

// The script (plots.gp), the pen force band shaded on the force plot.
std::string plotScript(const ForceBand& band);

}  // namespace baxter
