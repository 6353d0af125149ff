// Cooperative stop requests: a flag that a long computation polls (each Newton iteration,
// each power iteration, each load step) so that Stop in the GUI or SIGINT answers within one
// iteration. The computation then throws StopRequested and leaves its state as it was before
// the interrupted step.
#pragma once
#include <atomic>
#include <stdexcept>

namespace ancf {

/// The flag: null where nobody can ask for a stop. Lock-free, so a signal handler may set it.
using StopFlag = const std::atomic<bool>*;

/// Thrown out of a computation whose StopFlag was set.
class StopRequested : public std::runtime_error {
 public:
  StopRequested() : std::runtime_error("stopped on request") {}
};

inline bool stopRequested(StopFlag f) { return f && f->load(std::memory_order_relaxed); }
inline void throwIfStopRequested(StopFlag f) {
  if (stopRequested(f)) throw StopRequested();
}

}  // namespace ancf
