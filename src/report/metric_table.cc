#include "report/metric_table.h"

#include "report/drawing_score.h"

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
          "what failed (only when the run did not pass): sheet_not_found, sheet_not_touched, out_of_reach, "
          "no_final_picture, interrupted, robot_fault, safe_stop or bounds_missed; stop_reason or "
          "bounds_missed says why"),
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
      Row("drawing_shift_mm", "mm",
          "[x, y] the shift of the drawn ink that lines it up best with the expected drawing (phase "
          "correlation "
          "in the camera's front view, against the dots)")
          .drawn(),
      Row("drawing_offset_mm", "mm", "the length of that shift: how far the drawing lies from its place")
          .lower()
          .bound()
          .drawn(),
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
      Row("expected_length_mm", "mm", "length of the expected (planned strokes') centre line"),
      Row("ink_length_mm", "mm", "length of the drawn centre line (camera)").drawn(),
      Row("missing_length_mm", "mm",
          "length of the expected centre line with no drawn centre line within 1.5 mm (camera)")
          .lower()
          .bound()
          .drawn(),
      Row("extra_length_mm", "mm",
          "length of the drawn centre line farther than 1.5 mm from the expected one")
          .lower()
          .bound()
          .drawn(),
      Row("input_planned_match", "",
          "matchShapes I1 of the input's own drawing and the planned strokes (what planning loses or adds)")
          .lower()
          .bound(),
      Row("input_planned_chamfer_mm", "mm",
          "chamfer distance between the centre lines of the input's own drawing and the planned strokes "
          "(what planning loses or adds)")
          .lower()
          .bound(),
      Row("input_planned_p95_distance_mm", "mm",
          "95th percentile of the centre lines' distances: the input's own drawing and the planned strokes "
          "(what planning loses or adds)")
          .lower()
          .bound(),
      Row("input_planned_coverage", "",
          "coverage of the input's own line: the input's own drawing and the planned strokes (what planning "
          "loses or adds)")
          .higher()
          .bound(),
      Row("input_planned_spurious_ink", "",
          "ink farther than 1.5 mm from the input's own line: the input's own drawing and the planned "
          "strokes (what planning loses or adds)")
          .lower()
          .bound(),
      Row("input_planned_missing_length_mm", "mm",
          "length of the input's own line missing: the input's own drawing and the planned strokes (what "
          "planning loses or adds)")
          .lower()
          .bound(),
      Row("input_planned_extra_length_mm", "mm",
          "length of line added to the input's own: the input's own drawing and the planned strokes (what "
          "planning loses or adds)")
          .lower()
          .bound(),
      Row("input_drawn_match", "",
          "matchShapes I1 of the input's own drawing and the camera's drawing (the whole)")
          .lower()
          .bound()
          .drawn(),
      Row("input_drawn_chamfer_mm", "mm",
          "chamfer distance between the centre lines of the input's own drawing and the camera's drawing "
          "(the whole)")
          .lower()
          .bound()
          .drawn(),
      Row("input_drawn_p95_distance_mm", "mm",
          "95th percentile of the centre lines' distances: the input's own drawing and the camera's drawing "
          "(the whole)")
          .lower()
          .bound()
          .drawn(),
      Row("input_drawn_coverage", "",
          "coverage of the input's own line: the input's own drawing and the camera's drawing (the whole)")
          .higher()
          .bound()
          .drawn(),
      Row("input_drawn_spurious_ink", "",
          "ink farther than 1.5 mm from the input's own line: the input's own drawing and the camera's "
          "drawing (the whole)")
          .lower()
          .bound()
          .drawn(),
      Row("input_drawn_missing_length_mm", "mm",
          "length of the input's own line missing: the input's own drawing and the camera's drawing (the "
          "whole)")
          .lower()
          .bound()
          .drawn(),
      Row("input_drawn_extra_length_mm", "mm",
          "length of line added to the input's own: the input's own drawing and the camera's drawing (the "
          "whole)")
          .lower()
          .bound()
          .drawn(),
      Row("input_truth_match", "",
          "matchShapes I1 of the input's own drawing and the twin's true ink (the whole)")
          .lower()
          .bound()
          .truth(),
      Row("input_truth_chamfer_mm", "mm",
          "chamfer distance between the centre lines of the input's own drawing and the twin's true ink (the "
          "whole)")
          .lower()
          .bound()
          .truth(),
      Row("input_truth_p95_distance_mm", "mm",
          "95th percentile of the centre lines' distances: the input's own drawing and the twin's true ink "
          "(the whole)")
          .lower()
          .bound()
          .truth(),
      Row("input_truth_coverage", "",
          "coverage of the input's own line: the input's own drawing and the twin's true ink (the whole)")
          .higher()
          .bound()
          .truth(),
      Row("input_truth_spurious_ink", "",
          "ink farther than 1.5 mm from the input's own line: the input's own drawing and the twin's true "
          "ink (the whole)")
          .lower()
          .bound()
          .truth(),
      Row("input_truth_missing_length_mm", "mm",
          "length of the input's own line missing: the input's own drawing and the twin's true ink (the "
          "whole)")
          .lower()
          .bound()
          .truth(),
      Row("input_truth_extra_length_mm", "mm",
          "length of line added to the input's own: the input's own drawing and the twin's true ink (the "
          "whole)")
          .lower()
          .bound()
          .truth(),
      // Along each expected stroke, in the camera's front view (the
      // truth_ ones: in the twin's true ink).
      Row("stroke_coverage", "",
          "fraction of the expected strokes' length with ink across them (±1.5 mm), breaks of 0.5 mm or more "
          "counting as missing")
          .higher()
          .bound()
          .drawn(),
      Row("breaks", "",
          "runs of at least 0.5 mm along the expected strokes with no ink across them (±1.5 mm)")
          .lower()
          .bound()
          .drawn(),
      Row("break_length_mm", "mm", "the total length of those breaks").lower().bound().drawn(),
      Row("break_fraction", "", "the breaks' length over the expected strokes' length")
          .lower()
          .bound()
          .drawn(),
      Row("longest_break_mm", "mm", "the longest break").lower().bound().drawn(),
      Row("landing_missing_mm", "mm",
          "missing length within 10 mm of each stroke's start, mean over the strokes")
          .lower()
          .bound()
          .drawn(),
      Row("corner_distance_max_mm", "mm",
          "the largest distance from an expected corner (a turn of 45° or more) to the ink")
          .lower()
          .bound()
          .drawn(),
      Row("corner_distance_mean_mm", "mm", "the mean distance from the expected corners to the ink")
          .lower()
          .drawn(),
      Row("overshoot_max_mm", "mm",
          "the longest ink past a stroke's end along its line, beyond half the line's width")
          .lower()
          .bound()
          .drawn(),
      Row("overshoot_mean_mm", "mm", "the mean of that over every stroke start and end").lower().drawn(),
      Row("per_stroke", "", "those figures stroke by stroke"),
      // The twin's true ink, in a front view finer than the camera's.
      Row("truth_px_per_mm", "px/mm", "the scale of the true ink's front view").truth(),
      Row("truth_match_expected_drawn", "", "matchShapes I1 of the expected and the true ink pictures")
          .lower()
          .truth()
          .bound(),
      Row("truth_chamfer_mm", "mm", "chamfer distance of the true ink's centre line from the expected one")
          .lower()
          .truth()
          .bound(),
      Row("truth_p95_distance_mm", "mm", "95th percentile of the true and expected centre lines' distances")
          .lower()
          .truth()
          .bound(),
      Row("truth_coverage", "", "fraction of the expected line with true ink within 1.5 mm")
          .higher()
          .truth()
          .bound(),
      Row("truth_spurious_ink", "", "fraction of the true ink farther than 1.5 mm from any expected line")
          .lower()
          .truth()
          .bound(),
      Row("truth_stroke_coverage", "", "stroke_coverage in the true ink")
          .higher()
          .truth()
          .bound()
          .compare("true stroke cov.", 3),
      Row("truth_ink_length_mm", "mm", "length of the true ink's centre line").truth(),
      Row("truth_drawing_shift_mm", "mm",
          "[x, y] the shift of the true ink that lines it up best with the expected drawing (phase "
          "correlation, sheet frame)")
          .truth(),
      Row("truth_drawing_offset_mm", "mm",
          "the length of that shift: how far the drawing lies from its place")
          .lower()
          .truth()
          .bound(),
      Row("truth_missing_length_mm", "mm", "missing_length_mm of the true ink").lower().truth().bound(),
      Row("truth_extra_length_mm", "mm", "extra_length_mm of the true ink").lower().truth().bound(),
      Row("truth_breaks", "", "breaks along the expected strokes in the true ink")
          .lower()
          .truth()
          .bound()
          .compare("true breaks", 0),
      Row("truth_break_length_mm", "mm", "their total length").lower().truth().bound(),
      Row("truth_break_fraction", "", "their length over the expected strokes' length")
          .lower()
          .truth()
          .bound(),
      Row("truth_longest_break_mm", "mm", "the longest").lower().truth().bound(),
      Row("truth_landing_missing_mm", "mm",
          "missing true ink within 10 mm of each stroke's start, mean over the strokes")
          .lower()
          .truth()
          .bound(),
      Row("truth_corner_distance_max_mm", "mm",
          "the largest distance from an expected corner to the true ink")
          .lower()
          .truth()
          .bound(),
      Row("truth_corner_distance_mean_mm", "mm",
          "the mean distance from the expected corners to the true ink")
          .lower()
          .truth()
          .bound(),
      Row("truth_overshoot_max_mm", "mm", "the longest true ink past a stroke's end").lower().truth().bound(),
      Row("truth_overshoot_mean_mm", "mm", "the mean true ink past the stroke starts and ends")
          .lower()
          .truth(),
      Row("truth_per_stroke", "", "the true ink's figures stroke by stroke").truth(),
      // The sheet estimate against the truth.
      Row("plane_position_error_mm", "mm", "distance of the estimated sheet origin from the true one")
          .lower()
          .truth()
          .bound(),
      Row("plane_normal_error_deg", "deg", "angle between the estimated and the true sheet normals")
          .lower()
          .truth()
          .bound(),
      Row("plane_height_error_mm", "mm",
          "distance of the estimated sheet origin from the true sheet's plane, along the true normal")
          .lower()
          .truth()
          .bound(),
      Row("plane_height_offset_mm", "mm",
          "plane_height_error_mm with its sign: positive when the estimated sheet is below (beyond) the true "
          "paper's surface, negative when above it")
          .truth(),
      Row("before_touch_plane_height_offset_mm", "mm",
          "plane_height_offset_mm of the estimate before the touch; only when the sheet was touched")
          .truth(),
      Row("plane_yaw_error_deg", "deg",
          "angle between the estimated and the true sheet x axes (upper-left to upper-right dot) in the true "
          "plane")
          .lower()
          .truth()
          .bound(),
      Row("sheet_estimate", "",
          "how the sheet's pose was had (session.sheet_estimate.method): visual, touch, visual_then_touch or "
          "given"),
      Row("before_touch_plane_position_error_mm", "mm",
          "plane_position_error_mm of the estimate before the touch (the camera's or the given one, as "
          "believed); only when the sheet was touched")
          .truth(),
      Row("before_touch_plane_height_error_mm", "mm",
          "plane_height_error_mm of the estimate before the touch; only when the sheet was touched")
          .truth(),
      Row("before_touch_plane_normal_error_deg", "deg",
          "plane_normal_error_deg of the estimate before the touch; only when the sheet was touched")
          .truth(),
      Row("before_touch_plane_yaw_error_deg", "deg",
          "plane_yaw_error_deg of the estimate before the touch; only when the sheet was touched")
          .truth(),
      Row("touch_time_s", "s", "robot time spent touching the three dots (0: no touch)").lower().bound(),
      Row("touch_contacts_mm", "mm",
          "the paper's surface where the pen touched its three points (touch_points), robot base frame "
          "(session.sheet_estimate.touch.indentation_mm taken out)"),
      Row("touch_forces_n", "N", "the pressing force estimate at each of the three contacts"),
      Row("touch_points", "",
          "what the pen touched: dots (the sheet's three dots) or drawing (three points of the drawing's "
          "strokes, session.sheet_estimate.touch_points)"),
      // The rig's calibration the drawing ran with (run --calibration, --calibrate).
      Row("calibration_applied", "", "the drawing ran with a calibration of the hand camera and the pen tip"),
      Row("calibration_hand_camera_xyz_mm", "mm",
          "[x, y, z] the hand camera in the left hand's frame, as calibrated"),
      Row("calibration_hand_camera_rpy_deg", "deg",
          "[roll, pitch, yaw] its turn, as the URDF's joint has it"),
      Row("calibration_pen_tip_offset_mm", "mm",
          "[x, y, z] the pen's tip from the model's, in the pen's frame"),
      Row("calibration_camera_change_mm", "mm",
          "how far the calibration moved the camera from the model's mount"),
      Row("calibration_camera_change_deg", "deg", "how far it turned it"),
      Row("calibration_views", "", "pictures of the sheet the mount was found from"),
      Row("calibration_sheet_spread_mm", "mm",
          "the largest distance of the sheet's pose in one view from their mean, with the calibrated mount"),
      Row("calibration_sheet_spread_deg", "deg", "the largest turn of it"),
      Row("calibration_marks", "", "marks found in the calibration's picture"),
      Row("calibration_marks_residual_mm", "mm",
          "the largest distance of a mark from its place moved by their mean offset"),
      Row("calibration_marks_turn_deg", "deg", "the turn of the marks' pattern from the planned one"),
      Row("calibration_camera_error_mm", "mm", "the calibrated mount's distance from the true one")
          .lower()
          .truth(),
      Row("calibration_camera_error_deg", "deg", "its turn from the true one").lower().truth(),
      Row("calibration_camera_error_before_mm", "mm", "the model's mount's distance from the true one")
          .truth(),
      Row("calibration_camera_error_before_deg", "deg", "its turn from the true one").truth(),
      Row("calibration_pen_tip_error_mm", "mm", "the calibrated pen tip's distance from the true one")
          .truth(),
      Row("calibration_pen_tip_error_across_mm", "mm", "the same across the pen (its x and y)")
          .lower()
          .truth(),
      Row("calibration_pen_tip_error_before_mm", "mm", "the model's pen tip's distance from the true one")
          .truth(),
      // Following the sheet between strokes (session.sheet_tracking).
      Row("sheet_moves_seen", "", "moves of the sheet the hand camera saw between strokes (and followed)")
          .lower()
          .bound(),
      Row("sheet_track_pictures", "", "hand camera pictures looked at between strokes; only with tracking"),
      Row("sheet_track_misses", "", "those that did not show the four dots (the sheet taken as it was)"),
      Row("sheet_move_seen_mm", "mm",
          "[x, y] the sheet's move in its own plane since the drawing began, as last seen"),
      Row("sheet_move_seen_deg", "deg", "its turn about the sheet's normal, as last seen"),
      Row("sheet_move_seen_time_s", "s", "robot time of the picture that saw it"),
      // Completing the drawing (session.completion).
      Row("completion_passes", "",
          "passes that drew missing stretches again after the drawing (session.completion.passes at most)")
          .lower()
          .bound(),
      Row("completion_strokes", "", "the missing stretches drawn again, over every pass").lower().bound(),
      Row("completion_length_mm", "mm", "their pen-down length").lower().bound(),
      Row("completion_time_s", "s",
          "robot time of the completion's passes, from each first move to its picture")
          .lower()
          .bound(),
      Row("completion_detail", "",
          "each pass: the camera's coverage_before and the truth's, the stretches found missing and their "
          "missing_mm, whether it drew, drawn_length_mm, time_s, and a note when it could not draw"),
      Row("first_pass_coverage", "",
          "coverage of the drawing before the completion, as the camera saw it (coverage without one)")
          .higher()
          .drawn()
          .bound(),
      Row("first_pass_extra_length_mm", "mm",
          "extra_length_mm before the completion (the camera's): extra_length_mm minus it is the line the "
          "completion added off the plan")
          .drawn(),
      Row("first_pass_truth_coverage", "", "truth_coverage before the completion").higher().truth().bound(),
      Row("first_pass_truth_extra_length_mm", "mm",
          "truth_extra_length_mm before the completion: truth_extra_length_mm minus it is the true ink the "
          "completion added off the plan (it cannot be taken off)")
          .truth(),
      Row("first_pass_truth_spurious_ink", "",
          "truth_spurious_ink before the completion: truth_spurious_ink minus it is the ink the completion "
          "added off the lines (it cannot be taken off)")
          .truth(),
      Row("completion_remaining_stretches", "",
          "stretches the camera finds missing after the last pass, or in the drawing without a completion: "
          "what a further pass would draw (session.completion's own measure)")
          .lower()
          .drawn()
          .bound(),
      Row("completion_remaining_mm", "mm", "their missing length").lower().drawn().bound(),
      Row("completion_paper_offset_mm", "mm",
          "where the pen found the paper while drawing, along the sheet's normal from the estimate (positive "
          "beyond it): the stretches are drawn there when it is session.completion.min_paper_offset_mm off"),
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
      Row("pen_force_in_band_fraction_truth", "", "pen_force_in_band_fraction of the twin's true pen force")
          .higher()
          .truth()
          .bound(),
      Row("pen_force_in_band_fraction_estimate", "",
          "pen_force_in_band_fraction of the controller's force estimate (from the estimate's first contact)")
          .higher()
          .bound(),
      Row("pen_force_estimate_rms_error_n", "N",
          "RMS of the controller's force estimate minus the true force, from each stroke's first true "
          "contact to its end")
          .lower()
          .truth()
          .bound()
          .compare(),
      Row("pen_force_estimate_peak_error_n", "N",
          "largest |force estimate - true force| over the same ticks as pen_force_estimate_rms_error_n")
          .lower()
          .truth()
          .bound()
          .compare(),
      Row("longest_over_force_limit_s", "s",
          "longest continuous time the pen force was above the controller's pen_force_limit")
          .lower()
          .bound(),
      // The pen on the paper: the twin's true contact, on the robot the force
      // estimate above the session's contact_detection_force.
      Row("pen_lift_offs", "", "times the pen left the paper within a stroke, after the stroke's first touch")
          .lower(),
      Row("pen_lift_offs_per_s", "1/s",
          "pen_lift_offs per second of pen-down time after each stroke's first touch")
          .lower()
          .bound()
          .compare("lift-offs/s", 2),
      Row("pen_off_paper_fraction", "",
          "fraction of pen-down time, after each stroke's first touch, with the pen off the paper")
          .lower()
          .bound()
          .compare("off paper", 3),
      Row("max_pen_force_n", "N", "largest pen force of the session").lower().bound().compare(),
      Row("max_joint_torque_nm", "N·m", "largest commanded joint torque").lower().bound(),
      Row("max_measured_effort_nm", "N·m", "largest measured joint effort"),
      Row("sheet_residual_px", "px", "reprojection residual of the sheet estimate").lower(),
      Row("sheet_search_places", "",
          "places the left arm moved the hand camera to because the initial pose did not show the four dots "
          "(session.sheet_search; 0: it did)")
          .lower()
          .bound(),
      // The final picture, the camera's view of the drawing.
      Row("final_picture_search_place", "",
          "the place of the sheet search (from 1) the close final picture was taken from because the close "
          "pose did not show the four dots; 0: it did"),
      Row("final_picture_pose", "",
          "where the hand camera took the final picture: close (straight over the sheet, "
          "session.final_picture) "
          "or initial (the initial pose, in the sheet estimate's window)"),
      Row("final_picture_note", "", "why the final picture was not taken close when it was asked to be"),
      Row("final_picture_resolution", "px", "[width, height] of the final picture (a Baxter camera mode)"),
      Row("final_picture_mm_per_px", "mm",
          "paper seen by one pixel of the final picture, at the sheet's dots")
          .lower()
          .bound()
          .drawn(),
      // compare's ranking (report/drawing_score.h).
      Row("score", "", kDrawingScoreFormula).higher(),
      // Time.
      Row("drawing_time_s", "s", "robot time spent following the trajectory").bound().compare(),
      Row("settle_wait_s", "s",
          "of drawing_time_s, the time the pen was held above the strokes until the arm had settled "
          "(planning.settle_distance)")
          .lower()
          .bound(),
      Row("settle_timeouts", "",
          "holds above a stroke that ran into planning.settle_timeout: the pen came down before the arm had "
          "settled")
          .lower()
          .bound(),
      Row("landing_wait_s", "s",
          "of drawing_time_s, the time the pen was held on the strokes' first points until the controller's "
          "force estimate reached the force band (planning.landing_timeout)")
          .lower()
          .bound(),
      Row("landing_timeouts", "",
          "landings that ran into planning.landing_timeout: the stroke began before the pen pressed with the "
          "band's force")
          .lower()
          .bound(),
      Row("sim_time_s", "s", "robot time of the whole session"),
      Row("controller_update_us", "us",
          "computer time of one update of the drawing controller while drawing, mean (steady clock; 0 in a "
          "report rebuilt from a recording)"),
      Row("controller_update_max_us", "us", "the slowest update of the drawing controller while drawing"),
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
      Row("truth_from", "", "the served twin's truth the report judged the drawing by (report --truth)")
          .truth(),
      Row("truth_time_s", "s", "the served twin's robot time when it kept its truth (report --truth)")
          .truth(),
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
