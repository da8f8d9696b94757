// roscpp's process-wide set-up, with the errors a user can act on: which
// master, reached or not, and Ctrl-C turned into a clean stop. No ROS
// header here, so that programs outside hw/ can call it.
#pragma once

#include <string>

namespace baxter {

// The master to use: master_uri if given, else ROS_MASTER_URI, else
// http://localhost:11311.
std::string resolveMasterUri(const std::string& master_uri = "");

// Starts roscpp as node_name (with a unique suffix when anonymous) against
// the master; throws std::runtime_error naming the master when it does not
// answer within timeout_s. Ctrl-C and SIGTERM set stopRequested() instead
// of ending the process. Calls after the first return the same master.
std::string startRos(const std::string& node_name, const std::string& master_uri, double timeout_s,
                     bool anonymous = true);

// Puts the calling thread (and the threads it starts later, roscpp's
// among them) on the real-time round-robin scheduler at this priority, as a
// control loop should be, so that other work on the machine cannot delay
// its ticks; false when the system does not allow it (not root, no
// CAP_SYS_NICE), and nothing changes.
bool requestRealtimeScheduling(int priority);

// Whether Ctrl-C (or SIGTERM) was pressed since startRos.
bool stopRequested();

// A TCP port on 127.0.0.1 that nobody listens on now, and whether someone
// listens on one (for a private rosmaster).
int freeLoopbackPort();
bool loopbackPortOpen(int port);

// Leaves roscpp (at the end of a program).
void stopRos();

}  // namespace baxter
