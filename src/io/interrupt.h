// Ctrl-C and SIGTERM as a request to stop, seen by every long loop (the
// drawing session, the ROS watchdog, compare's process pool), so that a run
// stops where it is and keeps what it has instead of dying half-written.
#pragma once

namespace baxter {

// Installs handlers for SIGINT and SIGTERM that record the signal (the
// first one wins); programs call it once at start. A second signal of the
// same kind while a stop is under way ends the process at once.
void installInterruptHandlers();

// The signal that asked to stop (SIGINT or SIGTERM), 0 when none did.
int interruptSignal();

// Whether a stop was asked for.
inline bool interruptRequested() { return interruptSignal() != 0; }

// The exit status of a program stopped by that signal (130 for SIGINT, 143
// for SIGTERM), the shells' convention.
int interruptExitStatus(int signal_number);

// The signal's name as a person reads it ("Ctrl-C (SIGINT)", "SIGTERM").
const char* interruptName(int signal_number);

// Clears the request; for tests only.
void clearInterruptForTests();

}  // namespace baxter
