#include "ros_recording.h"

#include <ros/init.h>
#include <ros/time.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/Float64MultiArray.h>
#include <std_msgs/String.h>

#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "ros_conversions.h"

namespace baxter {

const char* const kRecordedScenarioTopic = "/baxter_draw/scenario";
const char* const kRecordedTrajectoryTopic = "/baxter_draw/trajectory";
const char* const kRecordedTicksTopic = "/baxter_draw/ticks";
const char* const kRecordedSheetTopic = "/baxter_draw/sheet";
const char* const kRecordedOutcomeTopic = "/baxter_draw/outcome";

namespace {

const char* const kCameraBeforeTopic = "/baxter_draw/camera_before";
const char* const kCameraAfterTopic = "/baxter_draw/camera_after";
const char* const kCameraBeforeInfoTopic = "/baxter_draw/camera_before_info";
const char* const kCameraAfterInfoTopic = "/baxter_draw/camera_after_info";

// Column names of the rows, so that a bag read by other tools explains
// itself.
const std::vector<std::string>& trajectoryColumns() {
  static const std::vector<std::string> columns{"time", "x", "y", "z", "vx", "vy", "vz", "drawing", "stroke"};
  return columns;
}

std::vector<std::string> tickColumns() {
  std::vector<std::string> c{"time"};
  for (const char* group : {"q", "q_desired", "dq", "effort", "commanded_torque"}) {
    for (int j = 0; j < kArmJoints; ++j) c.push_back(std::string(group) + std::to_string(j));
  }
  for (const char* group : {"pen_position", "pen_reference", "force_in_sheet"}) {
    for (const char* axis : {"x", "y", "z"}) c.push_back(std::string(group) + "_" + axis);
  }
  for (const char* name : {"normal_force", "true_force", "height_offset", "drawing", "contact", "stroke"}) {
    c.push_back(name);
  }
  return c;
}

std_msgs::Float64MultiArray table(const std::vector<std::string>& columns, size_t rows) {
  std_msgs::Float64MultiArray m;
  m.layout.dim.resize(2);
  m.layout.dim[0].label = "rows";
  m.layout.dim[0].size = static_cast<std::uint32_t>(rows);
  m.layout.dim[0].stride = static_cast<std::uint32_t>(rows * columns.size());
  std::string names;
  for (const std::string& c : columns) names += (names.empty() ? "" : " ") + c;
  m.layout.dim[1].label = names;
  m.layout.dim[1].size = static_cast<std::uint32_t>(columns.size());
  m.layout.dim[1].stride = static_cast<std::uint32_t>(columns.size());
  m.data.reserve(rows * columns.size());
  return m;
}

void appendPose(std::vector<double>& data, const Eigen::Isometry3d& pose) {
  const Eigen::Matrix4d& m = pose.matrix();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) data.push_back(m(r, c));
}

Eigen::Isometry3d readPose(const std::vector<double>& data, size_t& at) {
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = data.at(at++);
  Eigen::Isometry3d pose;
  pose.matrix() = m;
  return pose;
}

void writeFrame(rosbag::Bag& bag, const ros::Time& time, const char* image_topic, const char* info_topic,
                const CameraFrame& frame) {
  if (frame.image.empty()) return;
  sensor_msgs::Image image;
  bgrToImage(frame.image, image);
  image.header.stamp = time;
  image.header.frame_id = "left_hand_camera";
  bag.write(image_topic, time, image);
  sensor_msgs::CameraInfo info;
  cameraInfoFromIntrinsics(frame.intrinsics, info);
  info.header = image.header;
  bag.write(info_topic, time, info);
}

}  // namespace

void writeSessionRecord(rosbag::Bag& bag, double stamp, const SessionRecord& record) {
  const std::string& scenario_yaml = record.scenario_yaml;
  const PenTrajectory& trajectory = record.trajectory;
  const SessionResult& result = record.result;
  const ros::Time time(stamp);
  std_msgs::String scenario;
  scenario.data = scenario_yaml;
  bag.write(kRecordedScenarioTopic, time, scenario);

  std_msgs::Float64MultiArray samples = table(trajectoryColumns(), trajectory.samples.size());
  for (const PenSample& s : trajectory.samples) {
    samples.data.insert(samples.data.end(), {s.time, s.position.x(), s.position.y(), s.position.z(),
                                             s.velocity.x(), s.velocity.y(), s.velocity.z(),
                                             s.drawing ? 1.0 : 0.0, static_cast<double>(s.stroke)});
  }
  bag.write(kRecordedTrajectoryTopic, time, samples);

  const std::vector<std::string> columns = tickColumns();
  std_msgs::Float64MultiArray ticks = table(columns, result.log.size());
  for (const SessionTick& t : result.log) {
    auto& d = ticks.data;
    d.push_back(t.time);
    for (const JointVector* v : {&t.q, &t.q_desired, &t.dq, &t.effort, &t.commanded_torque}) {
      d.insert(d.end(), v->data(), v->data() + kArmJoints);
    }
    for (const Eigen::Vector3d* v : {&t.pen_position, &t.pen_reference, &t.force_in_sheet}) {
      d.insert(d.end(), v->data(), v->data() + 3);
    }
    d.insert(d.end(), {t.normal_force, t.true_force, t.height_offset, t.drawing ? 1.0 : 0.0,
                       t.contact ? 1.0 : 0.0, static_cast<double>(t.stroke)});
  }
  bag.write(kRecordedTicksTopic, time, ticks);

  std_msgs::Float64MultiArray sheet;
  sheet.layout.dim.resize(1);
  sheet.layout.dim[0].label = "rMo(16) cMo(16) rMc(16) residual_px frames dot_pixels(8)";
  appendPose(sheet.data, result.sheet.rMo);
  appendPose(sheet.data, result.sheet.cMo);
  appendPose(sheet.data, result.sheet.rMc);
  sheet.data.push_back(result.sheet.residual_px);
  sheet.data.push_back(result.sheet.frames);
  for (const Eigen::Vector2d& p : result.sheet.dot_pixels)
    sheet.data.insert(sheet.data.end(), {p.x(), p.y()});
  sheet.layout.dim[0].size = static_cast<std::uint32_t>(sheet.data.size());
  sheet.layout.dim[0].stride = sheet.layout.dim[0].size;
  bag.write(kRecordedSheetTopic, time, sheet);

  writeFrame(bag, time, kCameraBeforeTopic, kCameraBeforeInfoTopic, result.camera_before);
  writeFrame(bag, time, kCameraAfterTopic, kCameraAfterInfoTopic, result.camera_after);

  nlohmann::json outcome{
      {"completed", result.completed},          {"stop_reason", result.stop_reason},
      {"robot_fault", result.robot_fault},      {"drawing_time_s", result.drawing_time_s},
      {"settle_wait_s", result.settle_wait_s},  {"settle_timeouts", result.settle_timeouts},
      {"session_time_s", result.session_time_s}};
  outcome["failure"] = failureName(result.failure);
  // What a search that did not find the dots saw, for its picture.
  nlohmann::json candidates = nlohmann::json::array();
  for (const Eigen::Vector2d& p : result.sheet.dot_candidates) candidates.push_back({p.x(), p.y()});
  outcome["dot_candidates"] = candidates;
  // How the sheet was had and, when it was touched, the estimate before the
  // touch and the contacts.
  outcome["sheet_method"] = result.sheet_method;
  // The calibration's marks beside the drawing, blanked where it is judged.
  nlohmann::json marks = nlohmann::json::array();
  for (const Eigen::Vector2d& m : result.view.blanked_marks) marks.push_back({m.x(), m.y()});
  outcome["blanked_marks"] = marks;
  outcome["touch_time_s"] = result.touch_time_s;
  if (result.touched) {
    std::vector<double> before;
    appendPose(before, result.sheet_before_touch);
    outcome["sheet_before_touch"] = before;
    nlohmann::json contacts = nlohmann::json::array();
    for (const Eigen::Vector3d& c : result.touch_contacts) contacts.push_back({c.x(), c.y(), c.z()});
    outcome["touch_contacts"] = contacts;
    outcome["touch_forces"] = result.touch_forces;
    outcome["touch_points"] = result.touch_points;
  }
  // The completion's passes (their stretches without their paths).
  if (!result.completion.empty()) {
    nlohmann::json passes = nlohmann::json::array();
    for (const CompletionPass& pass : result.completion) {
      nlohmann::json stretches = nlohmann::json::array();
      for (const MissingStretch& m : pass.stretches)
        stretches.push_back({m.stroke, m.from_mm, m.to_mm, m.missing_mm});
      passes.push_back({{"coverage_before", pass.coverage_before},
                        {"truth_coverage_before", pass.truth_coverage_before},
                        {"truth_spurious_ink_before", pass.truth_spurious_ink_before},
                        {"extra_length_before_mm", pass.extra_length_before_mm},
                        {"truth_extra_length_before_mm", pass.truth_extra_length_before_mm},
                        {"stretches", stretches},
                        {"drawn_length_mm", pass.drawn_length_mm},
                        {"time_s", pass.time_s},
                        {"drawn", pass.drawn},
                        {"note", pass.note}});
    }
    outcome["completion"] = passes;
    outcome["completion_paper_offset_mm"] = result.completion_paper_offset_mm;
  }
  std_msgs::String text;
  text.data = outcome.dump();
  bag.write(kRecordedOutcomeTopic, time, text);
}

void appendSessionRecord(const std::string& bag_path, const SessionRecord& record) {
  // The robot's messages carry ROS time (ros::Time::now() when they were
  // recorded); the record comes after them on the same clock.
  const double stamp = ros::isInitialized() ? ros::Time::now().toSec() : ros::WallTime::now().toSec();
  rosbag::Bag bag;
  try {
    bag.open(bag_path, rosbag::bagmode::Append);
    bag.setCompression(rosbag::compression::LZ4);
  } catch (const std::exception& e) {
    throw std::runtime_error(bag_path + ": cannot add the session's record to the bag (" + e.what() + ")");
  }
  writeSessionRecord(bag, stamp, record);
  bag.close();
}

RecordedSession readSessionRecord(const std::string& bag_path) {
  rosbag::Bag bag;
  try {
    bag.open(bag_path, rosbag::bagmode::Read);
  } catch (const std::exception& e) {
    throw std::runtime_error(bag_path + ": cannot read the bag (" + e.what() + ")");
  }
  RecordedSession record;
  bool have[5] = {false, false, false, false, false};
  sensor_msgs::CameraInfo before_info, after_info;
  rosbag::View view(bag);
  if (view.size() > 0) record.duration_s = (view.getEndTime() - view.getBeginTime()).toSec();
  for (const rosbag::MessageInstance& m : view) {
    const std::string& topic = m.getTopic();
    ++record.topic_counts[topic];
    if (topic == kRecordedScenarioTopic) {
      if (auto s = m.instantiate<std_msgs::String>()) {
        record.scenario_yaml = s->data;
        have[0] = true;
      }
    } else if (topic == kRecordedTrajectoryTopic) {
      auto t = m.instantiate<std_msgs::Float64MultiArray>();
      if (!t) continue;
      const size_t width = trajectoryColumns().size();
      for (size_t at = 0; at + width <= t->data.size(); at += width) {
        const double* r = &t->data[at];
        PenSample s;
        s.time = r[0];
        s.position = Eigen::Vector3d(r[1], r[2], r[3]);
        s.velocity = Eigen::Vector3d(r[4], r[5], r[6]);
        s.drawing = r[7] > 0.5;
        s.stroke = static_cast<int>(r[8]);
        record.trajectory.samples.push_back(s);
      }
      have[1] = true;
    } else if (topic == kRecordedTicksTopic) {
      auto t = m.instantiate<std_msgs::Float64MultiArray>();
      if (!t) continue;
      const size_t width = tickColumns().size();
      for (size_t at = 0; at + width <= t->data.size(); at += width) {
        const double* r = &t->data[at];
        SessionTick tick;
        size_t i = 0;
        tick.time = r[i++];
        for (JointVector* v : {&tick.q, &tick.q_desired, &tick.dq, &tick.effort, &tick.commanded_torque}) {
          for (int j = 0; j < kArmJoints; ++j) (*v)[j] = r[i++];
        }
        for (Eigen::Vector3d* v : {&tick.pen_position, &tick.pen_reference, &tick.force_in_sheet}) {
          for (int j = 0; j < 3; ++j) (*v)[j] = r[i++];
        }
        tick.normal_force = r[i++];
        tick.true_force = r[i++];
        tick.height_offset = r[i++];
        tick.drawing = r[i++] > 0.5;
        tick.contact = r[i++] > 0.5;
        tick.stroke = static_cast<int>(r[i++]);
        record.result.log.push_back(tick);
      }
      have[2] = true;
    } else if (topic == kRecordedSheetTopic) {
      auto s = m.instantiate<std_msgs::Float64MultiArray>();
      if (!s || s->data.size() < 16 * 3 + 2 + 8) continue;
      size_t at = 0;
      SheetEstimate& e = record.result.sheet;
      e.rMo = readPose(s->data, at);
      e.cMo = readPose(s->data, at);
      e.rMc = readPose(s->data, at);
      e.residual_px = s->data[at++];
      e.frames = static_cast<int>(s->data[at++]);
      for (Eigen::Vector2d& p : e.dot_pixels) {
        p.x() = s->data[at++];
        p.y() = s->data[at++];
      }
      have[3] = true;
    } else if (topic == kRecordedOutcomeTopic) {
      auto s = m.instantiate<std_msgs::String>();
      if (!s) continue;
      const nlohmann::json o = nlohmann::json::parse(s->data, nullptr, false);
      if (o.is_discarded()) continue;
      record.result.completed = o.value("completed", false);
      record.result.stop_reason = o.value("stop_reason", std::string());
      record.result.robot_fault = o.value("robot_fault", false);
      const std::string failure = o.value("failure", std::string());
      for (SessionFailure f : kSessionFailures) {
        if (failure == failureName(f)) record.result.failure = f;
      }
      if (o.contains("dot_candidates") && o["dot_candidates"].is_array()) {
        for (const nlohmann::json& p : o["dot_candidates"]) {
          if (p.is_array() && p.size() == 2 && p[0].is_number() && p[1].is_number())
            record.result.sheet.dot_candidates.emplace_back(p[0].get<double>(), p[1].get<double>());
        }
      }
      record.result.sheet_method = o.value("sheet_method", std::string("visual"));
      if (o.contains("blanked_marks") && o["blanked_marks"].is_array()) {
        for (const nlohmann::json& m : o["blanked_marks"]) {
          if (m.is_array() && m.size() == 2 && m[0].is_number() && m[1].is_number())
            record.result.view.blanked_marks.emplace_back(m[0].get<double>(), m[1].get<double>());
        }
      }
      record.result.touch_time_s = o.value("touch_time_s", 0.0);
      const auto numbers = [&](const char* key, size_t count) {
        std::vector<double> values;
        if (!o.contains(key) || !o[key].is_array()) return values;
        for (const nlohmann::json& v : o[key]) {
          if (v.is_number()) values.push_back(v.get<double>());
          if (v.is_array())
            for (const nlohmann::json& x : v)
              if (x.is_number()) values.push_back(x.get<double>());
        }
        if (values.size() != count) values.clear();
        return values;
      };
      const std::vector<double> before = numbers("sheet_before_touch", 16);
      const std::vector<double> contacts = numbers("touch_contacts", 9);
      const std::vector<double> forces = numbers("touch_forces", 3);
      if (!before.empty() && !contacts.empty() && !forces.empty()) {
        record.result.touched = true;
        record.result.touch_points = o.value("touch_points", std::string());
        size_t at = 0;
        record.result.sheet_before_touch = readPose(before, at);
        for (int i = 0; i < 3; ++i) {
          record.result.touch_contacts[i] =
              Eigen::Vector3d(contacts[3 * i], contacts[3 * i + 1], contacts[3 * i + 2]);
          record.result.touch_forces[i] = forces[i];
        }
      }
      if (o.contains("completion") && o["completion"].is_array()) {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        const auto number = [nan](const nlohmann::json& j, const char* key) {
          return j.contains(key) && j[key].is_number() ? j[key].get<double>() : nan;
        };
        for (const nlohmann::json& p : o["completion"]) {
          if (!p.is_object()) continue;
          CompletionPass pass;
          pass.coverage_before = number(p, "coverage_before");
          pass.truth_coverage_before = number(p, "truth_coverage_before");
          pass.truth_spurious_ink_before = number(p, "truth_spurious_ink_before");
          pass.extra_length_before_mm = number(p, "extra_length_before_mm");
          pass.truth_extra_length_before_mm = number(p, "truth_extra_length_before_mm");
          pass.drawn_length_mm = p.value("drawn_length_mm", 0.0);
          pass.time_s = p.value("time_s", 0.0);
          pass.drawn = p.value("drawn", false);
          pass.note = p.value("note", std::string());
          if (p.contains("stretches") && p["stretches"].is_array()) {
            for (const nlohmann::json& m : p["stretches"]) {
              if (!m.is_array() || m.size() != 4) continue;
              MissingStretch stretch;
              stretch.stroke = m[0].is_number() ? m[0].get<int>() : 0;
              stretch.from_mm = m[1].is_number() ? m[1].get<double>() : 0.0;
              stretch.to_mm = m[2].is_number() ? m[2].get<double>() : 0.0;
              stretch.missing_mm = m[3].is_number() ? m[3].get<double>() : 0.0;
              pass.stretches.push_back(stretch);
            }
          }
          record.result.completion.push_back(std::move(pass));
        }
        record.result.completion_paper_offset_mm = number(o, "completion_paper_offset_mm");
      }
      record.result.drawing_time_s = o.value("drawing_time_s", 0.0);
      record.result.settle_wait_s = o.value("settle_wait_s", 0.0);
      record.result.settle_timeouts = o.value("settle_timeouts", 0);
      record.result.session_time_s = o.value("session_time_s", 0.0);
      have[4] = true;
    } else if (topic == kCameraBeforeTopic || topic == kCameraAfterTopic) {
      if (auto image = m.instantiate<sensor_msgs::Image>()) {
        CameraFrame& frame =
            topic == kCameraBeforeTopic ? record.result.camera_before : record.result.camera_after;
        frame.image = imageToBgr(*image);
        frame.time = image->header.stamp.toSec();
      }
    } else if (topic == kCameraBeforeInfoTopic) {
      if (auto info = m.instantiate<sensor_msgs::CameraInfo>()) before_info = *info;
    } else if (topic == kCameraAfterInfoTopic) {
      if (auto info = m.instantiate<sensor_msgs::CameraInfo>()) after_info = *info;
    }
  }
  record.result.sheet.last_frame = record.result.camera_before;
  if (before_info.width > 0) record.result.camera_before.intrinsics = intrinsicsFromCameraInfo(before_info);
  if (after_info.width > 0) record.result.camera_after.intrinsics = intrinsicsFromCameraInfo(after_info);
  const char* names[5] = {kRecordedScenarioTopic, kRecordedTrajectoryTopic, kRecordedTicksTopic,
                          kRecordedSheetTopic, kRecordedOutcomeTopic};
  for (int i = 0; i < 5; ++i) {
    if (!have[i]) {
      throw std::runtime_error(
          bag_path + ": no " + names[i] +
          " in the bag (it was not recorded by baxter-draw run --backend ros, or the run "
          "ended before it could be stored)");
    }
  }
  return record;
}

}  // namespace baxter
