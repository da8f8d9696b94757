#include "compare_pool.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <chrono>
#include <cstdio>

#include "io/interrupt.h"
#include "session/drawing_run.h"

namespace baxter {

bool CompareJob::drew() const {
  return done && exit.started && exit.signal == 0 &&
         (exit.exit_code == exit_status::kPassed || exit.exit_code == exit_status::kDrawingFailed);
}

std::string jobStatus(const CompareJob& job) {
  if (!job.done) return "not run";
  if (!job.exit.started) return "could not start";
  if (job.exit.signal) return "killed by signal " + std::to_string(job.exit.signal);
  switch (job.exit.exit_code) {
    case exit_status::kPassed:
      return "passed";
    case exit_status::kDrawingFailed:
      return "bounds missed";
    case 130:
    case 143:
      return "interrupted";
    default:
      return "error (exit status " + std::to_string(job.exit.exit_code) + ")";
  }
}

void runCompareJobs(std::vector<CompareJob>& queue, int jobs, const char* what,
                    const std::function<std::string(const CompareJob&)>& describe) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  size_t next = 0, finished = 0;
  std::vector<CompareJob*> running;
  auto reap = [&](pid_t pid, int status) {
    for (size_t i = 0; i < running.size(); ++i) {
      if (running[i]->pid != pid) continue;
      CompareJob& job = *running[i];
      job.exit.started = true;
      if (WIFEXITED(status)) job.exit.exit_code = WEXITSTATUS(status);
      if (WIFSIGNALED(status)) job.exit.signal = WTERMSIG(status);
      job.done = true;
      running.erase(running.begin() + static_cast<long>(i));
      ++finished;
      const std::string about =
          describe ? describe(job) : job.name + " run " + std::to_string(job.run + 1) + ": " + jobStatus(job);
      std::fprintf(stderr, "  %s: %zu of %zu runs done (%s), %.0f s\n", what, finished, queue.size(),
                   about.c_str(), std::chrono::duration<double>(Clock::now() - start).count());
      return;
    }
  };
  bool passed_on = false;
  for (;;) {
    while (!interruptRequested() && next < queue.size() && static_cast<int>(running.size()) < jobs) {
      CompareJob& job = queue[next++];
      ChildSpec spec;
      spec.argv = job.argv;
      spec.in_process = job.in_process;
      spec.stderr_path = job.log;
      spec.stdout_path = "/dev/null";
      spec.own_process_group = true;  // a stop reaches each run once, from here
      spec.handles_interrupts = true;
      job.pid = startChild(spec);
      if (job.pid < 0) {
        job.done = true;
        ++finished;
        continue;
      }
      running.push_back(&job);
    }
    if (running.empty()) break;
    if (interruptRequested() && !passed_on) {
      // Every run stops too, and says so in its own folder.
      for (CompareJob* job : running) kill(job->pid, interruptSignal());
      passed_on = true;
    }
    // Polled, so that a stop request between the check above and the wait
    // is passed on within a tick, not after a whole run.
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid > 0)
      reap(pid, status);
    else
      usleep(20000);
  }
}

}  // namespace baxter
