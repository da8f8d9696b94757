#include "ros_runtime.h"

#include <ros/master.h>
#include <ros/ros.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <pthread.h>
#include <sched.h>
#include <sys/socket.h>
#include <unistd.h>
#include <atomic>
#include <chrono>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <stdexcept>
#include <thread>

#include "io/interrupt.h"

namespace baxter {

namespace {

std::string g_master;

bool onLoopback(const std::string& uri) {
  return uri.find("://127.") != std::string::npos || uri.find("://localhost") != std::string::npos;
}

}  // namespace

std::string resolveMasterUri(const std::string& master_uri) {
  if (!master_uri.empty()) return master_uri;
  const char* env = std::getenv("ROS_MASTER_URI");
  if (env && *env) return env;
  return "http://localhost:11311";
}

std::string startRos(const std::string& node_name, const std::string& master_uri, double timeout_s,
                     bool anonymous) {
  if (ros::isInitialized()) return g_master;
  const std::string master = resolveMasterUri(master_uri);
  ros::M_string remappings;
  remappings["__master"] = master;
  // A node on a loopback master must be reachable on loopback too (the
  // machine's host name may not resolve).
  if (onLoopback(master) && !std::getenv("ROS_IP") && !std::getenv("ROS_HOSTNAME")) {
    remappings["__ip"] = "127.0.0.1";
  }
  std::uint32_t options = ros::init_options::NoSigintHandler | ros::init_options::NoRosout;
  if (anonymous) options |= ros::init_options::AnonymousName;
  ros::init(remappings, node_name, options);
  // The project's one stop request, which the session watches too.
  installInterruptHandlers();
  ros::master::setRetryTimeout(ros::WallDuration(0.5));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!ros::master::check()) {
    if (std::chrono::steady_clock::now() > deadline || interruptRequested()) {
      throw std::runtime_error("no ROS master answers at " + master +
                               " (set ROS_MASTER_URI to the robot's master, or start one: rosmaster --core)");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ros::start();
  g_master = master;
  return master;
}

bool requestRealtimeScheduling(int priority) {
  if (priority <= 0) return false;
  sched_param parameters{};
  parameters.sched_priority = std::min(priority, sched_get_priority_max(SCHED_RR));
  return pthread_setschedparam(pthread_self(), SCHED_RR, &parameters) == 0;
}

bool stopRequested() { return interruptRequested(); }

int freeLoopbackPort() {
  const int s = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = 0;  // the system picks one
  bind(s, reinterpret_cast<sockaddr*>(&address), sizeof address);
  socklen_t length = sizeof address;
  getsockname(s, reinterpret_cast<sockaddr*>(&address), &length);
  close(s);
  return ntohs(address.sin_port);
}

bool loopbackPortOpen(int port) {
  const int s = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = htons(static_cast<uint16_t>(port));
  const bool open = connect(s, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0;
  close(s);
  return open;
}

void stopRos() {
  if (ros::isStarted()) {
    ros::shutdown();
    ros::waitForShutdown();
  }
}

}  // namespace baxter
