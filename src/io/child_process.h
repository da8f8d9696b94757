// Other programs (gnuplot, compare's workers) started with an argument
// vector, never through a shell, so that no path or name from a user can
// become a command.
#pragma once

#include <sys/types.h>
#include <functional>
#include <string>
#include <vector>

namespace baxter {

// How a child program ended.
struct ChildExit {
  bool started = false;  // false: the program was not found or could not run
  int exit_code = -1;    // its exit status when it exited
  int signal = 0;        // the signal that ended it, 0 when it exited
  bool succeeded() const { return started && signal == 0 && exit_code == 0; }
  // "exit status 3", "killed by signal 9", "not found" for messages.
  std::string describe() const;
};

// What a child is started with.
struct ChildSpec {
  std::vector<std::string> argv;  // argv[0] is looked up on PATH unless it holds a '/'
  // Relative paths are the caller's (relative to the caller's directory,
  // not to working_dir).
  std::string working_dir;  // empty: the caller's
  std::string stdout_path;  // empty: inherited; else truncated and written
  std::string stderr_path;  // empty: inherited; "=stdout" for the same file as stdout
  // A process group of its own, so that a terminal's Ctrl-C reaches only
  // the parent, which passes it on once. The child is also sent SIGTERM if
  // the parent dies, so that no run is left behind as an orphan.
  bool own_process_group = false;
  // The child is one of this project's programs: SIGINT and SIGTERM stay
  // blocked across exec until its installInterruptHandlers() unblocks them,
  // so that a stop sent while it is still loading is not lost.
  bool handles_interrupts = false;
  // One of this program's own commands run in a forked copy of this
  // process instead of exec'ing argv: the libraries are loaded and the
  // models read already, so a sweep's run pays nothing to start. The copy
  // runs this, then exits with what it returns (1 for an exception it let
  // through), with the same files, folder and process group as an exec'ed
  // child. Only while this process has a single thread (a copy of a process
  // with others may hold their locks, and OpenMP's and OpenCV's pools would
  // be gone); otherwise argv is exec'ed as usual, which must run the same.
  std::function<int()> in_process;
};

// Whether startChild would run spec.in_process in a forked copy now.
bool canRunInForkedCopy();

// Whether this process is such a forked copy (for its messages).
bool isForkedCopy();

// Starts a child; returns its process id, or -1 when it could not be
// started (the program missing). Never runs a shell.
pid_t startChild(const ChildSpec& spec);

// Waits for the child pid; while waiting, a stop request (io/interrupt.h)
// is passed on to it as the same signal.
ChildExit waitChild(pid_t pid);

// Starts a child and waits for it.
ChildExit runChild(const ChildSpec& spec);

// Whether an executable of that name is on PATH (or at that path).
bool programAvailable(const std::string& name);

}  // namespace baxter
