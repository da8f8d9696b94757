#include "io/time_limited.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <mutex>
#include <new>
#include <sstream>

namespace baxter {

namespace {

using Clock = std::chrono::steady_clock;

std::shared_mutex& forkQuietMutex() {
  static std::shared_mutex mutex;
  return mutex;
}

// What the child writes to the pipe before it exits.
constexpr char kReturned = 'F';
constexpr char kBadAlloc = 'M';

// The caller's address space in bytes (0 if unknown), read before the fork.
std::size_t addressSpaceBytes() {
  std::ifstream statm("/proc/self/statm");
  std::size_t pages = 0;
  if (!(statm >> pages)) return 0;
  return pages * static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
}

// Lowers a limit of the child; never above the hard limit it inherited.
void lowerLimit(int resource, rlim_t soft, rlim_t hard) {
  struct rlimit current {};
  if (getrlimit(resource, &current) != 0) return;
  if (current.rlim_max != RLIM_INFINITY) {
    hard = std::min(hard, current.rlim_max);
    soft = std::min(soft, hard);
  }
  const struct rlimit wanted { soft, hard };
  setrlimit(resource, &wanted);
}

void setDisposition(int signal_number, void (*handler)(int)) {
  struct sigaction action {};
  action.sa_handler = handler;
  sigemptyset(&action.sa_mask);
  sigaction(signal_number, &action, nullptr);
}

double seconds(const struct timeval& t) { return static_cast<double>(t.tv_sec) + t.tv_usec * 1e-6; }

[[noreturn]] void runChild(const std::function<void()>& work, const TimeLimits& limits, int out, pid_t parent,
                           std::size_t address_space) {
  // The caller's handlers are not the child's: a stop request is the
  // caller's to act on (the child dies with it, below), and the limits'
  // signals must end the child, whatever a test harness installed.
  setDisposition(SIGINT, SIG_IGN);
  setDisposition(SIGTERM, SIG_IGN);
  setDisposition(SIGALRM, SIG_DFL);
  setDisposition(SIGXCPU, SIG_DFL);
  setDisposition(SIGPIPE, SIG_DFL);
  sigset_t limit_signals;
  sigemptyset(&limit_signals);
  sigaddset(&limit_signals, SIGALRM);
  sigaddset(&limit_signals, SIGXCPU);
  sigprocmask(SIG_UNBLOCK, &limit_signals, nullptr);
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(127);  // the caller died before the line above
  lowerLimit(RLIMIT_CORE, 0, 0);        // SIGXCPU would dump a core
  const auto cpu = static_cast<rlim_t>(std::ceil(std::max(limits.cpu_seconds, 1.0)));
  lowerLimit(RLIMIT_CPU, cpu, cpu + 1);  // SIGXCPU at the soft limit, SIGKILL one second later
  if (limits.extra_memory_bytes > 0 && address_space > 0) {
    const rlim_t memory = address_space + limits.extra_memory_bytes;
    lowerLimit(RLIMIT_AS, memory, memory);
  }
  // Should the caller stop waiting without dying (it cannot, but):
  alarm(static_cast<unsigned>(std::ceil(std::max(limits.wall_seconds, 1.0))) + 1);
  char result = kReturned;
  try {
    work();
  } catch (const std::bad_alloc&) {
    result = kBadAlloc;
  } catch (...) {
    // It threw: it finished.
  }
  ssize_t written;
  do {
    written = write(out, &result, 1);
  } while (written < 0 && errno == EINTR);
  // No exit handlers, no flushing of the caller's buffers, no leak check.
  _exit(0);
}

}  // namespace

ForkQuiet::ForkQuiet() : lock_(forkQuietMutex()) {}

std::string TimeLimitedOutcome::describe() const {
  std::ostringstream text;
  switch (kind) {
    case Kind::kFinished:
      text << "finished";
      break;
    case Kind::kTimedOut:
      text << "timed out";
      break;
    case Kind::kOutOfMemory:
      text << "ran out of memory";
      break;
    case Kind::kFailed:
      if (signal != 0)
        text << "ended by signal " << signal << " (" << strsignal(signal) << ")";
      else if (exit_code >= 0)
        text << "exit status " << exit_code;
      else
        text << "ended without a word";
      break;
    case Kind::kNotStarted:
      text << "could not be started: " << std::strerror(error);
      break;
  }
  return text.str();
}

TimeLimitedOutcome runTimeLimited(const std::function<void()>& work, const TimeLimits& limits) {
  TimeLimitedOutcome outcome;
  const std::size_t address_space = limits.extra_memory_bytes > 0 ? addressSpaceBytes() : 0;
  int channel[2];
  if (pipe2(channel, O_CLOEXEC) != 0) {
    outcome.error = errno;
    return outcome;
  }
  const pid_t parent = getpid();
  const auto start = Clock::now();
  std::unique_lock<std::shared_mutex> no_busy_thread(forkQuietMutex());
  const pid_t pid = fork();
  // The child never unlocks its copy (it ends with _exit) and never takes it.
  if (pid != 0) no_busy_thread.unlock();
  if (pid < 0) {
    outcome.error = errno;
    close(channel[0]);
    close(channel[1]);
    return outcome;
  }
  if (pid == 0) {
    close(channel[0]);
    runChild(work, limits, channel[1], parent, address_space);
  }
  close(channel[1]);

  // The child's word, or the end of the pipe when it dies, or the deadline.
  const auto deadline = start + std::chrono::duration_cast<Clock::duration>(
                                    std::chrono::duration<double>(std::max(limits.wall_seconds, 0.001)));
  char result = 0;
  bool killed = false;
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) {
      kill(pid, SIGKILL);
      killed = true;
      break;
    }
    struct pollfd watch {
      channel[0], POLLIN, 0
    };
    const int ready = poll(&watch, 1, static_cast<int>(std::min<long long>(left, 1000)));
    if (ready < 0 && errno != EINTR) {
      kill(pid, SIGKILL);
      killed = true;
      break;
    }
    if (ready <= 0) continue;
    const ssize_t got = read(channel[0], &result, 1);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) result = 0;  // the child ended without a word
    break;
  }
  close(channel[0]);

  int status = 0;
  struct rusage usage {};
  pid_t reaped;
  do {
    reaped = wait4(pid, &status, 0, &usage);
  } while (reaped < 0 && errno == EINTR);
  outcome.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  if (reaped == pid) outcome.cpu_seconds = seconds(usage.ru_utime) + seconds(usage.ru_stime);

  if (result == kReturned) {
    outcome.kind = TimeLimitedOutcome::Kind::kFinished;
  } else if (result == kBadAlloc) {
    outcome.kind = TimeLimitedOutcome::Kind::kOutOfMemory;
  } else if (killed) {
    outcome.kind = TimeLimitedOutcome::Kind::kTimedOut;
  } else if (reaped == pid && WIFSIGNALED(status)) {
    const int signal_number = WTERMSIG(status);
    // SIGXCPU at the soft limit, SIGKILL at the hard one, SIGALRM: limits.
    const bool cpu_limit = signal_number == SIGXCPU ||
                           (signal_number == SIGKILL && outcome.cpu_seconds >= std::ceil(limits.cpu_seconds));
    if (cpu_limit || signal_number == SIGALRM) {
      outcome.kind = TimeLimitedOutcome::Kind::kTimedOut;
    } else {
      outcome.kind = TimeLimitedOutcome::Kind::kFailed;
      outcome.signal = signal_number;
    }
  } else {
    outcome.kind = TimeLimitedOutcome::Kind::kFailed;
    if (reaped == pid && WIFEXITED(status)) outcome.exit_code = WEXITSTATUS(status);
  }
  return outcome;
}

}  // namespace baxter
