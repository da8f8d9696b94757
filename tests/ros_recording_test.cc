// The session's record added to a bag the robot recorded, and read back:
// the robot's messages stay, the record comes back field for field. No
// master: the bag is written and read as files.
#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <sensor_msgs/JointState.h>

#include <filesystem>
#include <opencv2/core.hpp>
#include <stdexcept>

#include "ros_recording.h"

namespace baxter {
namespace {

namespace fs = std::filesystem;

fs::path bagPath(const std::string& name) {
  const fs::path folder = fs::path(BAXTER_TEST_OUTPUT_DIR) / "ros_recording";
  fs::create_directories(folder);
  const fs::path path = folder / name;
  fs::remove(path);
  return path;
}

SessionRecord sampleRecord() {
  SessionRecord record;
  record.scenario_yaml = "name: recorded\n";
  for (int i = 0; i < 3; ++i) {
    PenSample s;
    s.time = 0.1 * i;
    s.position = Eigen::Vector3d(0.01 * i, -0.02, 0.003);
    s.velocity = Eigen::Vector3d(0.1, 0.0, -0.01 * i);
    s.drawing = i > 0;
    s.stroke = i > 0 ? 0 : -1;
    record.trajectory.samples.push_back(s);
  }
  for (int i = 0; i < 4; ++i) {
    SessionTick t;
    t.time = 0.002 * i;
    t.q = JointVector::Constant(0.1 * i);
    t.q_desired = JointVector::Constant(0.2 * i);
    t.dq = JointVector::Constant(-0.3 * i);
    t.effort = JointVector::Constant(1.5 * i);
    t.commanded_torque = JointVector::Constant(-2.5 * i);
    t.pen_position = Eigen::Vector3d(0.6, -0.1 * i, 0.01);
    t.pen_reference = Eigen::Vector3d(0.61, -0.1 * i, 0.0);
    t.force_in_sheet = Eigen::Vector3d(0.5, 0.25, 3.0 + i);
    t.normal_force = 3.0 + i;
    t.true_force = 2.5 + i;
    t.height_offset = -0.001 * i;
    t.drawing = i % 2 == 1;
    t.contact = i > 1;
    t.stroke = i - 1;
    record.result.log.push_back(t);
  }
  record.result.sheet.rMo.translation() = Eigen::Vector3d(0.7, 0.1, -0.2);
  record.result.sheet.cMo.translation() = Eigen::Vector3d(0.0, 0.05, 0.4);
  record.result.sheet.residual_px = 0.25;
  record.result.sheet.frames = 5;
  for (int i = 0; i < 4; ++i) record.result.sheet.dot_pixels[i] = Eigen::Vector2d(100 + i, 200 - i);
  record.result.camera_before.image = cv::Mat(8, 10, CV_8UC3, cv::Scalar(10, 20, 30));
  record.result.camera_before.intrinsics.width = 10;
  record.result.camera_before.intrinsics.height = 8;
  record.result.camera_before.intrinsics.fx = 403.0;
  record.result.camera_after.image = cv::Mat(8, 10, CV_8UC3, cv::Scalar(40, 50, 60));
  record.result.completed = false;
  record.result.stop_reason = "stopped on purpose";
  record.result.robot_fault = true;
  record.result.failure = SessionFailure::kOutOfReach;
  record.result.sheet.dot_candidates = {Eigen::Vector2d(1.5, 2.5), Eigen::Vector2d(3.0, 4.0)};
  record.result.drawing_time_s = 12.5;
  record.result.session_time_s = 20.25;
  return record;
}

TEST(RosRecording, TheRecordAddedToTheRobotsBagReadsBackBesideItsMessages) {
  const fs::path path = bagPath("run.bag");
  {
    // The robot's recording, as RosBaxter leaves it once it stopped.
    rosbag::Bag bag;
    bag.open(path.string(), rosbag::bagmode::Write);
    sensor_msgs::JointState state;
    state.name = {"right_s0"};
    state.position = {0.5};
    for (int i = 0; i < 3; ++i) bag.write("/robot/joint_states", ros::Time(1000.0 + i), state);
    bag.close();
  }
  const SessionRecord written = sampleRecord();
  appendSessionRecord(path.string(), written);

  const RecordedSession read = readSessionRecord(path.string());
  EXPECT_EQ(read.topic_counts.at("/robot/joint_states"), 3);
  for (const char* topic : {kRecordedScenarioTopic, kRecordedTrajectoryTopic, kRecordedTicksTopic,
                            kRecordedSheetTopic, kRecordedOutcomeTopic}) {
    EXPECT_EQ(read.topic_counts.at(topic), 1) << topic;
  }
  EXPECT_EQ(read.topic_counts.at("/baxter_draw/camera_before"), 1);
  EXPECT_EQ(read.topic_counts.at("/baxter_draw/camera_after_info"), 1);
  EXPECT_GT(read.duration_s, 0.0);

  EXPECT_EQ(read.scenario_yaml, written.scenario_yaml);
  ASSERT_EQ(read.trajectory.samples.size(), written.trajectory.samples.size());
  for (size_t i = 0; i < written.trajectory.samples.size(); ++i) {
    const PenSample &a = read.trajectory.samples[i], &b = written.trajectory.samples[i];
    EXPECT_EQ(a.time, b.time);
    EXPECT_EQ(a.position, b.position);
    EXPECT_EQ(a.velocity, b.velocity);
    EXPECT_EQ(a.drawing, b.drawing);
    EXPECT_EQ(a.stroke, b.stroke);
  }
  ASSERT_EQ(read.result.log.size(), written.result.log.size());
  for (size_t i = 0; i < written.result.log.size(); ++i) {
    const SessionTick &a = read.result.log[i], &b = written.result.log[i];
    EXPECT_EQ(a.time, b.time);
    EXPECT_EQ(a.q, b.q);
    EXPECT_EQ(a.q_desired, b.q_desired);
    EXPECT_EQ(a.dq, b.dq);
    EXPECT_EQ(a.effort, b.effort);
    EXPECT_EQ(a.commanded_torque, b.commanded_torque);
    EXPECT_EQ(a.pen_position, b.pen_position);
    EXPECT_EQ(a.pen_reference, b.pen_reference);
    EXPECT_EQ(a.force_in_sheet, b.force_in_sheet);
    EXPECT_EQ(a.normal_force, b.normal_force);
    EXPECT_EQ(a.true_force, b.true_force);
    EXPECT_EQ(a.height_offset, b.height_offset);
    EXPECT_EQ(a.drawing, b.drawing);
    EXPECT_EQ(a.contact, b.contact);
    EXPECT_EQ(a.stroke, b.stroke);
  }
  const SheetEstimate &sheet = read.result.sheet, &sheet_written = written.result.sheet;
  EXPECT_EQ(sheet.rMo.matrix(), sheet_written.rMo.matrix());
  EXPECT_EQ(sheet.cMo.matrix(), sheet_written.cMo.matrix());
  EXPECT_EQ(sheet.residual_px, sheet_written.residual_px);
  EXPECT_EQ(sheet.frames, sheet_written.frames);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(sheet.dot_pixels[i], sheet_written.dot_pixels[i]);
  ASSERT_EQ(read.result.camera_before.image.size(), written.result.camera_before.image.size());
  EXPECT_EQ(cv::norm(read.result.camera_before.image, written.result.camera_before.image, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(read.result.camera_after.image, written.result.camera_after.image, cv::NORM_INF), 0.0);
  EXPECT_EQ(read.result.camera_before.intrinsics.fx, 403.0);
  EXPECT_EQ(read.result.completed, written.result.completed);
  EXPECT_EQ(read.result.stop_reason, written.result.stop_reason);
  EXPECT_EQ(read.result.robot_fault, written.result.robot_fault);
  EXPECT_EQ(read.result.failure, written.result.failure);
  EXPECT_EQ(read.result.sheet.dot_candidates, written.result.sheet.dot_candidates);
  EXPECT_EQ(read.result.drawing_time_s, written.result.drawing_time_s);
  EXPECT_EQ(read.result.session_time_s, written.result.session_time_s);
}

TEST(RosRecording, AddingToABagThatIsNotThereSaysWhichBag) {
  const fs::path path = bagPath("missing.bag");
  try {
    appendSessionRecord(path.string(), sampleRecord());
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace baxter
