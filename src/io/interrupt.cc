#include "io/interrupt.h"

#include <signal.h>
#include <unistd.h>
#include <atomic>

namespace baxter {

namespace {

std::atomic<int> g_signal{0};

extern "C" void onInterrupt(int signal_number) {
  int none = 0;
  if (!g_signal.compare_exchange_strong(none, signal_number) && none == signal_number) {
    // Asked twice: the person means it.
    _exit(128 + signal_number);
  }
}

}  // namespace

void installInterruptHandlers() {
  struct sigaction action {};
  action.sa_handler = onInterrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART: a blocking wait returns to look at the flag
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  // A parent of this project may have started us with them blocked, so
  // that a stop sent while we were loading waits for the handler.
  sigset_t stops;
  sigemptyset(&stops);
  sigaddset(&stops, SIGINT);
  sigaddset(&stops, SIGTERM);
  sigprocmask(SIG_UNBLOCK, &stops, nullptr);
}

int interruptSignal() { return g_signal.load(std::memory_order_relaxed); }

int interruptExitStatus(int signal_number) { return 128 + signal_number; }

const char* interruptName(int signal_number) {
  switch (signal_number) {
    case SIGINT:
      return "Ctrl-C (SIGINT)";
    case SIGTERM:
      return "SIGTERM";
    default:
      return "a signal";
  }
}

void clearInterruptForTests() { g_signal = 0; }

}  // namespace baxter
