#include "report/metric_table.h"

namespace baxter {

namespace {

// One row of the table, its flags set by name.
struct Row {
  MetricInfo info;
  Row(const char* name, const char* unit, const char* meaning) {
    info.name = name;
    info.unit = unit;
    info.meaning = meaning;
  }
  Row& lower() {
    info.better = Better::kLower;
    return *this;
  }
  Row& higher() {
    info.better = Better::kHigher;
    return *this;
  }
  Row& truth() {
    info.needs_truth = true;
    return *this;
  }
  Row& bound() {
    info.boundable = true;
    return *this;
  }
  Row& drawn() {
    info.from_drawn_picture = true;
    return *this;
  }
  Row& measurable() {
    info.must_be_measurable = true;
    return *this;
  }
  Row& compare(const char* heading = "", int precision = 2) {
    info.compared = true;
    info.compare_heading = heading;
    info.compare_precision = precision;
    return *this;
  }
};

std::vector<MetricInfo> buildTable() {
  const Row rows[] = {
      // The outcome.
      Row("completed", "", "the drawing went through to its end"),
      Row("stop_reason", "", "why the drawing stopped early (only when it did)"),
      Row("interrupted", "", "a stop request (Ctrl-C, SIGTERM) ended the run where it was"),
      Row("interrupt_signal", "", "the signal that stopped the run (only when one did)"),
      Row("passed", "", "completed and every bound met"),
      Row("failure", "",
          "what failed (only when the run did not pass): sheet_not_found, out_of_reach, no_final_picture, "
          "interrupted, robot_fault, safe_stop or bounds_missed; stop_reason or bounds_missed says why"),
      Row("bounds_missed", "", "the bounds the drawing missed, as text (only when it missed one)"),
      Row("backend", "", "the robot the drawing was made on"),
      // The drawing against the expected one.
      Row("match_expected_planned", "",
          "matchShapes I1 (Hu moments, the thesis's eq. 30) of the expected and the planned (pen path) "
          "pictures; 0 identical")
          .lower()
          .bound()
          .compare("exp/planned", 2),
      Row("match_expected_drawn", "", "matchShapes I1 of the expected and the drawn (camera) pictures")
          .lower()
          .bound()
          .drawn()
          .compare("exp/drawn", 2),
      Row("chamfer_mm", "mm", "symmetric mean distance between the expected and the drawn centre lines")
          .lower()
          .bound()
          .drawn()
          .measurable()
          .compare("chamfer mm", 2),
      Row("p95_distance_mm", "mm", "95th percentile of the centre lines' distances, both ways")
          .lower()
          .bound()
          .drawn(),
      Row("coverage", "", "fraction of the expected line with drawn ink within 1.5 mm")
          .higher()
          .bound()
          .drawn()
          .measurable()
          .compare("coverage", 3),
      Row("spurious_ink", "", "fraction of the drawn ink farther than 1.5 mm from any expected line")
          .lower()
          .bound()
          .drawn()
          .measurable()
          .compare("spurious", 3),
      Row("planned_chamfer_mm", "mm", "chamfer distance of the measured pen path from the expected drawing")
          .lower()
          .bound(),
      Row("planned_coverage", "", "coverage of the expected drawing by the measured pen path")
          .higher()
          .bound(),
      // The sheet estimate against the truth.
      Row("plane_position_error_mm", "mm", "distance of the estimated sheet origin from the true one")
          .lower()
          .truth()
          .bound(),
      Row("plane_normal_error_deg", "deg", "angle between the estimated and the true sheet normals")
          .lower()
          .truth()
          .bound(),
      // The pen force (the twin's true force, the estimate on the robot).
      Row("pen_force_band_n", "N",
          "[min, max], the band the pen force is judged against (the controller's own)"),
      Row("pen_force_band_set_by_controller", "",
          "false when the controller sets no force (position) and the velocity controller's default band "
          "stands in"),
      Row("pen_force_in_band_fraction", "",
          "fraction of each stroke's time, from its first contact to its end, with the pen force in the band")
          .higher()
          .bound()
          .compare("force in band", 3),
      Row("max_pen_force_n", "N", "largest pen force of the session").lower().bound().compare(),
      Row("max_joint_torque_nm", "N·m", "largest commanded joint torque").lower().bound(),
      Row("max_measured_effort_nm", "N·m", "largest measured joint effort"),
      Row("sheet_residual_px", "px", "reprojection residual of the sheet estimate").lower(),
      // Time.
      Row("drawing_time_s", "s", "robot time spent following the trajectory").bound().compare(),
      Row("sim_time_s", "s", "robot time of the whole session"),
      Row("wall_time_s", "s",
          "wall-clock time of the whole run, from the program's start to just before metrics.json, the last "
          "file, was written (report.html shows it as it was just before the page; rebuilt from a recording, "
          "the session's own)"),
      Row("real_time_factor", "", "robot time over wall-clock time").higher(),
      Row("wall_time_breakdown_s", "s", "wall-clock time of each phase of the program"),
      Row("versions", "", "the libraries' versions"),
      // A report rebuilt from a recording.
      Row("report_from", "", "the recording the report was rebuilt from"),
      Row("recorded_messages", "", "messages in the recording, per topic"),
      Row("report_wall_time_s", "s", "wall-clock time of rebuilding the report"),
      // The control loop over ROS.
      Row("ros_ticks", "", "control ticks of the session over ROS"),
      Row("ros_missed_ticks", "", "ticks that started a whole period late").lower(),
      Row("ros_max_tick_gap_ms", "ms", "the longest time between two ticks").lower(),
      Row("ros_max_state_age_ms", "ms", "the oldest joint state a tick read").lower(),
      Row("ros_realtime_scheduling", "", "the control loop ran on the real-time scheduler"),
  };
  std::vector<MetricInfo> table;
  for (const Row& row : rows) table.push_back(row.info);
  return table;
}

}  // namespace

const std::vector<MetricInfo>& metricTable() {
  static const std::vector<MetricInfo> table = buildTable();
  return table;
}

const MetricInfo* findMetric(const std::string& name) {
  for (const MetricInfo& metric : metricTable()) {
    if (name == metric.name) return &metric;
  }
  return nullptr;
}

const std::vector<std::string>& boundableMetricNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const MetricInfo& metric : metricTable()) {
      if (metric.boundable) out.push_back(metric.name);
    }
    return out;
  }();
  return names;
}

std::vector<const MetricInfo*> comparedMetrics() {
  std::vector<const MetricInfo*> out;
  for (const MetricInfo& metric : metricTable()) {
    if (metric.compared) out.push_back(&metric);
  }
  return out;
}

std::string metricNote(const MetricInfo& metric) {
  std::string note = metric.unit;
  const char* way = metric.better == Better::kLower    ? "lower is better"
                    : metric.better == Better::kHigher ? "higher is better"
                                                       : "";
  if (*way) note += (note.empty() ? "" : ", ") + std::string(way);
  return note;
}

}  // namespace baxter
