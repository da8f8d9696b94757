#include "io/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "io/interrupt.h"

namespace baxter {

std::string ChildExit::describe() const {
  std::ostringstream text;
  if (!started)
    text << "could not be started";
  else if (signal != 0)
    text << "ended by signal " << signal;
  else
    text << "exit status " << exit_code;
  return text.str();
}

bool programAvailable(const std::string& name) {
  if (name.find('/') != std::string::npos) return access(name.c_str(), X_OK) == 0;
  const char* path = std::getenv("PATH");
  std::stringstream folders(path ? path : "/usr/local/bin:/usr/bin:/bin");
  for (std::string folder; std::getline(folders, folder, ':');) {
    if (folder.empty()) folder = ".";
    const std::string candidate = folder + "/" + name;
    struct stat info {};
    if (stat(candidate.c_str(), &info) == 0 && S_ISREG(info.st_mode) && access(candidate.c_str(), X_OK) == 0)
      return true;
  }
  return false;
}

namespace {

bool forked_copy = false;

// SIGINT and SIGTERM, the stop requests (io/interrupt.h).
sigset_t stopSignals() {
  sigset_t stops;
  sigemptyset(&stops);
  sigaddset(&stops, SIGINT);
  sigaddset(&stops, SIGTERM);
  return stops;
}

// The child's side of startChild up to exec (or the function): its signal
// mask, process group, files, folder and standard input. Only
// async-signal-safe calls.
void prepareChild(const ChildSpec& spec, pid_t parent) {
  const sigset_t stops = stopSignals();
  sigprocmask(spec.handles_interrupts ? SIG_BLOCK : SIG_UNBLOCK, &stops, nullptr);
  if (spec.own_process_group) {
    setpgid(0, 0);
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(126);  // the parent died before the line above
  }
  // The output files first: their paths, like working_dir's, are the
  // caller's, relative to the caller's directory.
  if (!spec.stdout_path.empty()) {
    const int fd = open(spec.stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0 || dup2(fd, STDOUT_FILENO) < 0) _exit(126);
  }
  if (spec.stderr_path == "=stdout") {
    if (dup2(STDOUT_FILENO, STDERR_FILENO) < 0) _exit(126);
  } else if (!spec.stderr_path.empty()) {
    const int fd = open(spec.stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0 || dup2(fd, STDERR_FILENO) < 0) _exit(126);
  }
  if (!spec.working_dir.empty() && chdir(spec.working_dir.c_str()) != 0) _exit(126);
  const int null_in = open("/dev/null", O_RDONLY | O_CLOEXEC);
  if (null_in >= 0) dup2(null_in, STDIN_FILENO);
}

// The forked copy's run: this process's signal handlers stay (they are the
// program's own), the stop signals blocked meanwhile are taken now.
[[noreturn]] void runForkedCopy(const ChildSpec& spec, pid_t parent) {
  forked_copy = true;
  prepareChild(spec, parent);
  const sigset_t stops = stopSignals();
  sigprocmask(SIG_UNBLOCK, &stops, nullptr);
  int status = 1;
  try {
    status = spec.in_process();
  } catch (const std::exception& e) {
    std::cerr << (spec.argv.empty() ? std::string("child")
                                    : std::filesystem::path(spec.argv[0]).filename().string())
              << ": " << e.what() << "\n";
    if (interruptRequested()) status = interruptExitStatus(interruptSignal());
  } catch (...) {
  }
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  // Not exit(): the parent's atexit handlers and static destructors are
  // the parent's.
  _exit(status);
}

}  // namespace

bool canRunInForkedCopy() {
  std::error_code error;
  int threads = 0;
  for (auto it = std::filesystem::directory_iterator("/proc/self/task", error);
       !error && it != std::filesystem::directory_iterator(); it.increment(error))
    ++threads;
  return !error && threads == 1;
}

bool isForkedCopy() { return forked_copy; }

pid_t startChild(const ChildSpec& spec) {
  if (spec.in_process && canRunInForkedCopy()) {
    // What the copy writes must not be written twice.
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);
    const sigset_t stops = stopSignals();
    sigset_t old;
    // Blocked across the fork, so that a stop sent meanwhile reaches the
    // copy once its set-up is done (and the parent as it was).
    if (spec.handles_interrupts) pthread_sigmask(SIG_BLOCK, &stops, &old);
    const pid_t parent = getpid();
    const pid_t pid = fork();
    if (pid == 0) runForkedCopy(spec, parent);
    if (spec.handles_interrupts) pthread_sigmask(SIG_SETMASK, &old, nullptr);
    return pid < 0 ? -1 : pid;
  }
  if (spec.argv.empty() || !programAvailable(spec.argv[0])) return -1;
  std::vector<char*> argv;
  for (const std::string& a : spec.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  // A pipe closed on exec tells the parent whether exec worked.
  int status_pipe[2];
  if (pipe2(status_pipe, O_CLOEXEC) != 0) return -1;
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    close(status_pipe[0]);
    close(status_pipe[1]);
    return -1;
  }
  if (pid == 0) {
    // Only async-signal-safe calls from here on.
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    prepareChild(spec, parent);
    execvp(argv[0], argv.data());
    const int error = errno;
    ssize_t ignored = write(status_pipe[1], &error, sizeof error);
    (void)ignored;
    _exit(127);
  }
  close(status_pipe[1]);
  int error = 0;
  ssize_t got;
  do {
    got = read(status_pipe[0], &error, sizeof error);
  } while (got < 0 && errno == EINTR);
  close(status_pipe[0]);
  if (got > 0) {
    int ignored = 0;
    while (waitpid(pid, &ignored, 0) < 0 && errno == EINTR) {
    }
    return -1;
  }
  return pid;
}

ChildExit waitChild(pid_t pid) {
  ChildExit result;
  if (pid <= 0) return result;
  result.started = true;
  bool passed_on = false;
  int status = 0;
  for (;;) {
    // The signal handler has no SA_RESTART, so a stop request wakes the
    // wait and is passed on here.
    if (interruptRequested() && !passed_on) {
      kill(pid, interruptSignal());
      passed_on = true;
    }
    const pid_t done = waitpid(pid, &status, 0);
    if (done == pid) break;
    if (done < 0 && errno != EINTR) return result;
  }
  if (WIFEXITED(status)) {
    result.exit_code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    result.signal = WTERMSIG(status);
  }
  return result;
}

ChildExit runChild(const ChildSpec& spec) { return waitChild(startChild(spec)); }

}  // namespace baxter
