// The ROS half of backends.cc, built as a module of its own
// (libbaxter_backend_ros.so) that backends.cc loads only when a command
// asks for the robot, reads a robot's bag or measures the ROS round trip:
// roscpp and rosbag are some thirty libraries the twin's runs, which a
// sweep starts by the thousand, never load. backends.cc is still the one
// place that decides which backends there are; this is what it calls.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "backends.h"

namespace baxter {

// What the module gives, as one table of functions, so that nothing but
// its one entry point is looked up by name.
struct RosBackendModule {
  // Connects to the robot (a line about it unless options.quiet), asks
  // confirm whether it may move (unless options.yes or a dry run) and
  // enables it (unless a dry run).
  std::unique_ptr<OpenedBackend> (*open)(const BackendOptions& options,
                                         void (*confirm)(const RobotBackend& robot, const std::string& plan));
  RecordedRun (*readRecordedRun)(const std::string& bag_path);
  nlohmann::json (*measureRoundTrip)(const std::string& program, const std::string& echo_argument);
  int (*runEcho)();
};

}  // namespace baxter

// The module's entry point, by this name.
extern "C" const baxter::RosBackendModule* baxterRosBackendModule();
