#include "report/plot_script.h"

#include <sstream>
#include <stdexcept>

#include "report/run_log.h"

namespace baxter {

const std::vector<std::string>& plotColumns() {
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> drawn = {"time_s",         "pen_height_m", "force_x",        "force_y",
                                      "normal_force_n", "true_force_n", "height_offset_m"};
    for (const char* group : {"q", "q_des", "torque"})
      for (int i = 0; i < kArmJoints; ++i) drawn.push_back(group + std::to_string(i));
    std::vector<std::string> ordered;
    for (const LogColumn& column : logColumns()) {
      for (const std::string& name : drawn)
        if (name == column.name) ordered.push_back(name);
    }
    return ordered;
  }();
  return columns;
}

int plotColumnNumber(const std::string& name) {
  const std::vector<std::string>& columns = plotColumns();
  for (size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i) + 1;
  throw std::logic_error("the plots draw no column " + name);
}

std::string plotScript(const ForceBand& band) {
  // Joint columns by number: gnuplot's column() within a loop.
  const std::string q = std::to_string(plotColumnNumber("q0"));
  const std::string q_desired = std::to_string(plotColumnNumber("q_des0"));
  const std::string torque = std::to_string(plotColumnNumber("torque0"));
  std::ostringstream g;
  g << "# Plots of a drawing's log (plot_data.csv: the plotted columns of every few ticks of log.csv); run "
       "`gnuplot plots.gp`\n"
       "# in this folder to redraw them.\n"
       "set datafile separator ','\nset key autotitle columnhead\nset grid\n"
       "set terminal pngcairo size 1400,1000 font 'sans,10'\n"
       "set output 'plot_joints.png'\nset multiplot layout 4,2 title 'Desired (dashed) and measured joint "
       "positions'\n"
       "names = 's0 s1 e0 e1 w0 w1 w2'\n"
       "do for [i=0:6] {\n  set title word(names, i+1)\n  set xlabel 'time (s)'\n  set ylabel 'rad'\n"
       "  plot 'plot_data.csv' using 1:(column("
    << q << "+i)) with lines lw 1.5 title 'measured', '' using 1:(column(" << q_desired
    << "+i)) with lines dt 2 lw 1.5 title 'desired'\n}\nunset multiplot\n"
       "set terminal pngcairo size 1200,500 font 'sans,10'\n"
       "set output 'plot_forces.png'\nset title 'End-point force in the sheet frame'\nset xlabel 'time (s)'\n"
       "set ylabel 'N'\n";
  g << "set object 1 rect from graph 0, first " << band.min << " to graph 1, first " << band.max
    << " fc rgb '#d8f0d8' fs solid 0.5 behind\n";
  g << "plot 'plot_data.csv' using 1:'force_x' with lines title 'x', '' using 1:'force_y' with lines title "
       "'y', "
       "'' using 1:'normal_force_n' with lines lw 2 title 'pressing (estimated)', "
       "'' using 1:'true_force_n' with lines lw 1 dt 3 title 'pressing (true, twin only)'\n"
       "unset object 1\n"
       "set output 'plot_height.png'\nset title 'Pen height above the estimated sheet and the force-adaptive "
       "offset'\n"
       "set ylabel 'm'\nplot 'plot_data.csv' using 1:'pen_height_m' with lines title 'pen tip height', "
       "'' using 1:'height_offset_m' with lines title 'height offset'\n"
       "set output 'plot_torques.png'\nset title 'Commanded joint torques'\nset ylabel 'N m'\n"
       "plot for [i=0:6] 'plot_data.csv' using 1:(column("
    << torque << "+i)) with lines title word(names, i+1)\n";
  return g.str();
}

}  // namespace baxter
