// A drawing on the robot, kept in a rosbag: the robot's topics as they came
// and went, and the session's own data (scenario, planned trajectory, every
// control tick, the sheet estimate, the camera pictures, the outcome) on
// /baxter_draw/... topics, so that `baxter-draw report BAG` can rebuild the
// run's pictures, plots and report. No ROS header here.
#pragma once

#include <map>
#include <string>

#include "planning/pen_trajectory.h"
#include "session/drawing_session.h"

namespace rosbag {
class Bag;
}

namespace baxter {

// The session's topics.
extern const char* const kRecordedScenarioTopic;    // std_msgs/String, effective scenario YAML
extern const char* const kRecordedTrajectoryTopic;  // std_msgs/Float64MultiArray, one row a sample
extern const char* const kRecordedTicksTopic;       // std_msgs/Float64MultiArray, one row a tick
extern const char* const kRecordedSheetTopic;       // std_msgs/Float64MultiArray
extern const char* const kRecordedOutcomeTopic;     // std_msgs/String, JSON

// Writes the session's data into an open bag at the given time (s since
// the epoch).
void writeSessionRecord(rosbag::Bag& bag, double stamp, const std::string& scenario_yaml,
                        const PenTrajectory& trajectory, const SessionResult& result);

struct RecordedSession {
  std::string scenario_yaml;
  PenTrajectory trajectory;
  // The log, sheet estimate, camera pictures and outcome; the pictures'
  // evaluation is left to DrawingSession::evaluate.
  SessionResult result;
  std::map<std::string, long> topic_counts;  // messages per recorded topic
  double duration_s = 0.0;                   // from the first to the last message
};

// Reads a bag written by `baxter-draw run --backend ros`; throws naming the
// bag and what is missing.
RecordedSession readSessionRecord(const std::string& bag_path);

}  // namespace baxter
