// SIGINT and SIGTERM ask a run or study to stop (before its next Newton iteration) while a
// StopOnSignals is alive; the handler resets itself, so a second signal ends the program at
// once. The command then exits 128 + the signal (130, 143) with its files complete.
#pragma once
#include <atomic>
#include <csignal>

#include "Stop.hpp"

namespace ancf::cli {

inline std::atomic<bool> gStopRequested{false};
inline volatile std::sig_atomic_t gStopSignal = 0;

extern "C" inline void ancfOnStopSignal(int sig) {
  gStopSignal = sig;
  gStopRequested.store(true);
}

class StopOnSignals {
 public:
  StopOnSignals() {
    gStopRequested = false;
    gStopSignal = 0;
    struct sigaction sa {};
    sa.sa_handler = ancfOnStopSignal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND;
    sigaction(SIGINT, &sa, &oldInt_);
    sigaction(SIGTERM, &sa, &oldTerm_);
  }
  ~StopOnSignals() {
    sigaction(SIGINT, &oldInt_, nullptr);
    sigaction(SIGTERM, &oldTerm_, nullptr);
  }
  StopOnSignals(const StopOnSignals&) = delete;
  StopOnSignals& operator=(const StopOnSignals&) = delete;
  StopFlag flag() const { return &gStopRequested; }
  /// The signal that asked to stop, 0 where none came.
  int signal() const { return gStopSignal; }

 private:
  struct sigaction oldInt_ {
  }, oldTerm_{};
};

}  // namespace ancf::cli
