// The round trip from a joint state to a joint command through ROS on this
// machine, as the backend's control loop sees it: measured against an echo
// node in another process (baxter-bench --json reports it).
#pragma once

#include <string>

namespace baxter {

struct RosRoundTrip {
  int sent = 0;
  int received = 0;
  double median_ms = 0.0;
  double p99_ms = 0.0;
  double max_ms = 0.0;
  std::string master;           // the master used
  bool private_master = false;  // started for the measurement (none answered)
};

// Publishes `count` joint states at rate_hz; the echo node (this program
// run again with echo_argument) answers each with a joint command. Uses
// ROS_MASTER_URI, or starts a private rosmaster on a free loopback port.
RosRoundTrip measureRosRoundTrip(const std::string& program, const std::string& echo_argument, int count,
                                 double rate_hz);

// The echo node's main: answers joint states with joint commands until
// Ctrl-C or SIGTERM; returns the exit status.
int runRosEcho();

}  // namespace baxter
