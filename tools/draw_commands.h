// baxter-draw's commands as its command line gave them, and the one entry
// point of the commands' library (libbaxter_commands.so) that does them.
// baxter-draw reads its command line before it loads that library and all
// it needs (OpenCV's codecs with GDAL, ViSP, MuJoCo, OSMesa: some two
// hundred libraries, most of a short command's time), so that --help, a
// refused command line or a misspelt command cost none of it; the twin's
// runs then never load ROS either (backends_ros.h).
#pragma once

#include <string>
#include <vector>

#include "draw_play.h"
#include "draw_run.h"
#include "draw_sweep.h"

namespace baxter {

// The strokes command's options as typed, millimetres and mm/s.
struct StrokesOptions {
  std::string input;
  std::string out_dir = "out/strokes";
  double mm_per_px = 0.0;
  std::string size;
  std::string centre = "0,0";
  int threshold = 70;
  std::string tracing = "graph";
  std::string order = "auto";
  std::string timing = "smooth";
  double speed_mm_s = 50.0;
  double acceleration_mm_s2 = 500.0;
  double hover_mm = 50.0;
  double corner_mm = 0.25;
  double tolerance_mm = 0.05;
  double spur_px = 0.0;
  bool allow_long = false;  // more strokes or a longer drawing than the planner's bounds
};

// One command line: the command's name and the options of every command
// (the named one's as parsed, the others' defaults).
struct DrawCommand {
  std::string name;  // camera, strokes, run, report, compare, sweep, sweep-task, ...
  // camera
  std::string camera_out = "out/camera";
  std::string camera_pose = "drawing_ready";
  StrokesOptions strokes;
  RunOptions run;
  RunOptions calibrate;  // calibrate: the scenario, folder, seed and backend as run takes them
  // report
  std::string report_bag, report_out;
  std::string report_truth;  // report --truth: the served twin's truth folder
  // compare
  std::vector<std::string> compare_scenarios;
  int compare_runs = 3;
  int compare_jobs = 1;
  std::string compare_out;
  SweepOptions sweep;
  // sweep-task, sweep-status, sweep-collect
  std::string task_dir;
  int task_index = 0;
  std::string status_dir;
  std::string collect_dir;
  int collect_keep = 3;
  double collect_budget = 2000.0;
  PlayOptions play;
};

}  // namespace baxter

// Does the command and returns the program's exit status (an error: its
// line on standard error, 1, or 130/143 when interrupted). Installs the
// handlers of Ctrl-C and SIGTERM first, which unblocks the two signals:
// baxter-draw keeps them blocked while it loads this library, so that a
// stop asked for meanwhile is seen, not lost. Found by this name.
extern "C" int baxterDrawCommand(const baxter::DrawCommand& command);
