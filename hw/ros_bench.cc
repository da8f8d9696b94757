#include "ros_bench.h"

#include <baxter_core_msgs/JointCommand.h>
#include <ros/master.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "ros_conversions.h"
#include "ros_runtime.h"

namespace baxter {

namespace {

using Clock = std::chrono::steady_clock;

pid_t spawn(const std::vector<std::string>& argv) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    freopen("/dev/null", "w", stdout);
    execvp(args[0], args.data());
    _exit(127);
  }
  return pid;
}

void stop(pid_t pid) {
  if (pid <= 0) return;
  kill(pid, SIGINT);
  for (int i = 0; i < 100; ++i) {
    if (waitpid(pid, nullptr, WNOHANG) == pid) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
}

}  // namespace

RosRoundTrip measureRosRoundTrip(const std::string& program, const std::string& echo_argument, int count,
                                 double rate_hz) {
  RosRoundTrip figures;
  pid_t master = -1;
  std::string uri = resolveMasterUri();
  {
    // Is anyone there? (A private master otherwise.)
    const size_t colon = uri.rfind(':');
    const int port = colon == std::string::npos ? 11311 : std::atoi(uri.c_str() + colon + 1);
    const bool loopback =
        uri.find("127.0.0.1") != std::string::npos || uri.find("localhost") != std::string::npos;
    if (!loopback || !loopbackPortOpen(port)) {
      const int free = freeLoopbackPort();
      uri = "http://127.0.0.1:" + std::to_string(free);
      setenv("ROS_MASTER_URI", uri.c_str(), 1);
      master = spawn({"rosmaster", "--core", "-p", std::to_string(free)});
      for (int i = 0; i < 300 && !loopbackPortOpen(free); ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      figures.private_master = true;
    }
  }
  setenv("ROS_MASTER_URI", uri.c_str(), 1);
  figures.master = uri;
  const pid_t echo = spawn({program, echo_argument});
  try {
    requestRealtimeScheduling(30);
    startRos("baxter_bench", uri, 5.0);
    ros::NodeHandle node;
    std::mutex mutex;
    std::vector<Clock::time_point> sent(count);
    std::vector<double> trips;
    trips.reserve(count);
    ros::Subscriber answers = node.subscribe<baxter_core_msgs::JointCommand>(
        limbTopic(ArmSide::kRight, "joint_command"), 100,
        [&](const baxter_core_msgs::JointCommand::ConstPtr& m) {
          const auto now = Clock::now();
          if (m->command.empty()) return;
          const int i = static_cast<int>(m->command[0]);
          std::lock_guard<std::mutex> lock(mutex);
          if (i >= 0 && i < count)
            trips.push_back(std::chrono::duration<double, std::milli>(now - sent[i]).count());
        },
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
    ros::Publisher states = node.advertise<sensor_msgs::JointState>(topic::kJointStates, 100);
    ros::AsyncSpinner spinner(1);
    spinner.start();
    const auto deadline = Clock::now() + std::chrono::seconds(10);
    while ((states.getNumSubscribers() == 0 || answers.getNumPublishers() == 0) && Clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    if (states.getNumSubscribers() == 0) throw std::runtime_error("the echo node did not come up");
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    sensor_msgs::JointState state;
    state.name.assign(armJointNames(ArmSide::kRight).begin(), armJointNames(ArmSide::kRight).end());
    state.position.assign(7, 0.0);
    state.velocity.assign(7, 0.0);
    state.effort.assign(7, 0.0);
    const auto period =
        std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / rate_hz));
    auto next = Clock::now();
    for (int i = 0; i < count; ++i) {
      state.position[0] = i;
      {
        std::lock_guard<std::mutex> lock(mutex);
        sent[i] = Clock::now();
      }
      states.publish(state);
      next += period;
      std::this_thread::sleep_until(next);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    spinner.stop();
    figures.sent = count;
    std::lock_guard<std::mutex> lock(mutex);
    figures.received = static_cast<int>(trips.size());
    if (!trips.empty()) {
      std::sort(trips.begin(), trips.end());
      figures.median_ms = trips[trips.size() / 2];
      figures.p99_ms = trips[std::min(trips.size() - 1, trips.size() * 99 / 100)];
      figures.max_ms = trips.back();
    }
  } catch (...) {
    stop(echo);
    stop(master);
    throw;
  }
  stopRos();
  stop(echo);
  stop(master);
  return figures;
}

int runRosEcho() {
  requestRealtimeScheduling(30);
  startRos("baxter_bench_echo", "", 5.0);
  ros::NodeHandle node;
  ros::Publisher commands =
      node.advertise<baxter_core_msgs::JointCommand>(limbTopic(ArmSide::kRight, "joint_command"), 100);
  baxter_core_msgs::JointCommand command;
  command.mode = baxter_core_msgs::JointCommand::VELOCITY_MODE;
  command.names.assign(armJointNames(ArmSide::kRight).begin(), armJointNames(ArmSide::kRight).end());
  command.command.assign(7, 0.0);
  ros::Subscriber states = node.subscribe<sensor_msgs::JointState>(
      topic::kJointStates, 100,
      [&](const sensor_msgs::JointState::ConstPtr& m) {
        if (m->position.empty()) return;
        command.command[0] = m->position[0];
        commands.publish(command);
      },
      ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
  while (ros::ok() && !stopRequested())
    ros::spinOnce(), std::this_thread::sleep_for(std::chrono::microseconds(100));
  stopRos();
  return 0;
}

}  // namespace baxter
