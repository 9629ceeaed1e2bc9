#include "stop_signals.h"

#include <pthread.h>

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <mutex>
#include <thread>

namespace gig::app {

namespace {

// Set before the handlers are installed; read by the signal thread.
std::atomic<StopCleanup> g_cleanup{nullptr};

[[noreturn]] void EndWith(int signal) {
  std::signal(signal, SIG_DFL);
  sigset_t just;
  sigemptyset(&just);
  sigaddset(&just, signal);
  pthread_sigmask(SIG_UNBLOCK, &just, nullptr);
  std::raise(signal);
  std::_Exit(128 + signal);  // not reached: the signal ends the process
}

// The first stop signal sets the flag; a second one ends the process at once,
// with that signal.
void Take(int signal) {
  int none = 0;
  if (!ProcessStopFlag().compare_exchange_strong(none, signal)) EndWith(signal);
}

// In a handler (a thread that does not block the signals): only the flag, or
// the end; the clean-up of a command that ends at once needs a normal thread.
extern "C" void OnStopSignal(int signal) {
  if (g_cleanup.load() != nullptr) EndWith(signal);
  Take(signal);
}

// On the signal thread: a command that ends at once cleans up first.
void TakeOnThread(int signal) {
  if (const StopCleanup cleanup = g_cleanup.load()) {
    cleanup();
    EndWith(signal);
  }
  Take(signal);
}

sigset_t StopSignals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}

}  // namespace

StopFlag& StopRequest() { return ProcessStopFlag(); }

// A process-directed signal goes to any thread that does not block it, and
// gig has threads of its own and of the libraries it loads (OpenBLAS starts
// its workers when a plugin that links it is loaded). Two signals sent back
// to back could then be handled at once on two threads, and which one finds
// the other's flag set would be a race (seen: a SIGINT then a SIGTERM ending
// the process with SIGINT). So the calling thread blocks both, as does every
// thread created after (they inherit the mask), and one thread takes them in
// the order the kernel hands them out (lower numbers first when both are
// pending). The handler stays for threads created before, which do not block
// them (none: main calls this first thing).
void CatchStopSignals() {
  static std::once_flag once;
  std::call_once(once, [] {
    struct sigaction action = {};
    action.sa_handler = OnStopSignal;
    // One handler at a time: of two signals, the second is the second.
    action.sa_mask = StopSignals();
    action.sa_flags = SA_RESTART;
    for (int signal : {SIGINT, SIGTERM}) sigaction(signal, &action, nullptr);
    const sigset_t set = StopSignals();
    pthread_sigmask(SIG_BLOCK, &set, nullptr);
    std::thread([set] {
      for (;;) {
        int signal = 0;
        if (sigwait(&set, &signal) == 0) TakeOnThread(signal);
      }
    }).detach();
  });
}

void EndOnStopSignals(StopCleanup cleanup) {
  g_cleanup.store(cleanup);
  CatchStopSignals();
}

const char* SignalName(int signal) { return signal == SIGINT ? "SIGINT" : signal == SIGTERM ? "SIGTERM" : "a signal"; }

}  // namespace gig::app
