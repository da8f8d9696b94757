#include "start_bench.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <vector>

extern char** environ;

namespace baxter {

namespace {

// One start of `program --help`, its wall time in ms.
double startOnce(const std::string& program) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  std::string help = "--help";
  std::vector<char*> argv{const_cast<char*>(program.c_str()), help.data(), nullptr};
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = -1;
  const int failed = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (failed) throw std::runtime_error(program + ": cannot be started (" + std::strerror(failed) + ")");
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR)
      throw std::runtime_error(program + ": cannot wait for it (" + std::strerror(errno) + ")");
  }
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error(program + " --help did not exit with status 0");
  }
  return ms;
}

}  // namespace

double measureProcessStartMilliseconds(const std::string& program, int runs) {
  startOnce(program);
  std::vector<double> times;
  for (int i = 0; i < std::max(runs, 1); ++i) times.push_back(startOnce(program));
  std::sort(times.begin(), times.end());
  const size_t n = times.size();
  return n % 2 ? times[n / 2] : (times[n / 2 - 1] + times[n / 2]) / 2;
}

}  // namespace baxter
