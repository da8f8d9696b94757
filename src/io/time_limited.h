// Work that might never return (a third-party parser on hostile input), run
// in a forked child process under limits of processor time, wall-clock time
// and memory, so that the caller always gets an answer.
//
// The child is a fork() of the caller, without exec: it runs the work on a
// copy of the caller's memory and only reports back whether it finished.
// After fork() in a process that has threads, POSIX allows only
// async-signal-safe calls until exec; the work here is ordinary C++ (it
// allocates, may throw). glibc makes malloc and stdio safe across fork (it
// holds their locks over the fork), which is what parsing needs. A lock
// held by another thread at the instant of the fork (the dynamic loader's,
// say) could still leave the child blocked; the wall-clock limit then ends
// it and the caller is told the work did not finish: the guard fails safe,
// never by blocking the caller.
//
// AddressSanitizer's allocator (GCC 12) is not made safe across fork: a
// thread in it at the instant of the fork leaves the child blocked on its
// lock, and work that was never hostile is reported as not finished. A
// thread that spends long stretches allocating (the twin's background
// renderer) holds a ForkQuiet meanwhile, and runTimeLimited forks only when
// none is held.
#pragma once

#include <cstddef>
#include <functional>
#include <shared_mutex>
#include <string>

namespace baxter {

// Held by a thread over work that allocates heavily; runTimeLimited waits
// for every holder before it forks. Not to be held while waiting for
// something a runTimeLimited caller may have to do first.
class ForkQuiet {
 public:
  ForkQuiet();
  ForkQuiet(const ForkQuiet&) = delete;
  ForkQuiet& operator=(const ForkQuiet&) = delete;

 private:
  std::shared_lock<std::shared_mutex> lock_;
};

struct TimeLimits {
  // Processor time the child may use (RLIMIT_CPU, whole seconds, rounded
  // up): the limit that counts, unaffected by how busy the machine is.
  double cpu_seconds = 5;
  // Wall-clock time: a backstop for a child that is blocked, not computing.
  double wall_seconds = 60;
  // Address space the child may add to the caller's (RLIMIT_AS); 0: none.
  std::size_t extra_memory_bytes = 0;
};

struct TimeLimitedOutcome {
  enum class Kind {
    kFinished,     // the work returned or threw (it did not run away)
    kTimedOut,     // a time limit ended it
    kOutOfMemory,  // it threw std::bad_alloc (the memory limit)
    kFailed,       // it ended otherwise (a signal, an exit of its own)
    kNotStarted,   // no child process (fork or pipe failed)
  };
  Kind kind = Kind::kNotStarted;
  int signal = 0;           // kFailed: the signal that ended the child, 0 if none
  int exit_code = -1;       // kFailed: its exit status when it exited
  int error = 0;            // kNotStarted: errno
  double cpu_seconds = 0;   // processor time the child used
  double wall_seconds = 0;  // from the fork to the end of the child
  bool finished() const { return kind == Kind::kFinished; }
  // "ended by signal 11", "exit status 1", "fork: Resource temporarily
  // unavailable" for messages about kFailed and kNotStarted.
  std::string describe() const;
};

// Runs work in a forked child within limits; waits for it (a stop request,
// io/interrupt.h, does not end the wait early: the child ignores SIGINT and
// SIGTERM and the wait is bounded). The child dies with the caller.
TimeLimitedOutcome runTimeLimited(const std::function<void()>& work, const TimeLimits& limits);

}  // namespace baxter
