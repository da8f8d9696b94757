// A drawing on the robot, kept in a rosbag: RosBaxter records the robot's
// topics as they came and went; once it has closed the bag, the recorder
// here adds the session's record (src/session/session_record.h: scenario,
// planned trajectory, every control tick, the sheet estimate, the camera
// pictures, the outcome) on /baxter_draw/... topics, so that `baxter-draw
// report BAG` can rebuild the run's pictures, plots and report. The robot
// backend knows nothing of the session. No ROS header here.
#pragma once

#include <map>
#include <string>

#include "session/session_record.h"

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

// Writes the session's record into an open bag at the given time (s since
// the epoch).
void writeSessionRecord(rosbag::Bag& bag, double stamp, const SessionRecord& record);

// Adds the session's record to the closed bag at bag_path (the robot's
// recording of the run, RosBaxter::stopRecording), stamped now (ROS time
// once roscpp runs, as the robot's messages were); throws naming the bag
// when it cannot be written.
void appendSessionRecord(const std::string& bag_path, const SessionRecord& record);

// A session's record read back from a bag, with what the bag held.
struct RecordedSession : SessionRecord {
  std::map<std::string, long> topic_counts;  // messages per recorded topic
  double duration_s = 0.0;                   // from the first to the last message
};

// Reads a bag written by `baxter-draw run --backend ros`; throws naming the
// bag and what is missing.
RecordedSession readSessionRecord(const std::string& bag_path);

}  // namespace baxter
