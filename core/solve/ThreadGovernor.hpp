// How many OpenMP threads the element loops of an assembly use (issue 21, part 1). On a machine
// whose cores are taken by other processes, a team of two threads waits at every barrier for a
// thread the scheduler has taken off its core (measured: a 32 × 32 explicit step 5× slower on two
// threads than on one). The governor times the loops at one thread and at the full thread count,
// interleaved, keeps the faster for a while (longer and longer while the choice stands), and
// tries again; a sudden slowdown of the parallel loops starts a new trial at once. Any thread
// count gives the same bits (the assembly's node-disjoint groups), so the choice changes only
// the time. ANCF_ADAPTIVE_THREADS=0 turns it off (always the full count).
#pragma once
#include <algorithm>
#include <cstdlib>
#include <cstring>

namespace ancf {

class ThreadGovernor {
 public:
  /// The thread count for the next loops, at most `available` (omp_get_max_threads()).
  int threads(int available) {
    if (available != available_) *this = ThreadGovernor(available, adaptive_);
    if (available_ <= 1 || !adaptive_ || !enabled()) return available_;
    if (trial_ < kTrialCalls) return trial_ % 2 == 0 ? 1 : available_;
    return chosen_;
  }
  /// The wall time [s] of the loops just run with `threads` threads.
  void record(int threads, double seconds) {
    if (available_ <= 1 || !adaptive_ || !enabled()) return;
    if (trial_ < kTrialCalls) {
      (threads == 1 ? one_ : many_) += seconds;
      ++trial_;
      // One call each tells a clear case (an idle machine, or cores taken by others); a close
      // one takes three each.
      const bool clear = trial_ == 2 && (many_ > 1.25 * one_ || many_ < 0.8 * one_);
      if (clear || trial_ == kTrialCalls) decide();
      return;
    }
    // The parallel loops became much slower than when chosen: the load changed, try again.
    if (threads > 1 && seconds > 2.0 * manyMean_) return restart(kShortestHold);
    if (--hold_ <= 0) restart(nextHold_);
  }

 private:
  static constexpr int kTrialCalls = 6;  ///< at most, interleaved: one, full, one, full, one, full
  static constexpr int kShortestHold = 16, kLongestHold = 2048;
  ThreadGovernor(int available, bool adaptive) : adaptive_(adaptive), available_(available), chosen_(available) {}

 public:
  ThreadGovernor() = default;
  /// Always the full thread count from now on (the tests of bit-identity across counts).
  void fix() { adaptive_ = false; }

 private:
  static bool enabled() {
    static const bool on = [] {
      const char* env = std::getenv("ANCF_ADAPTIVE_THREADS");
      return !(env && std::strcmp(env, "0") == 0);
    }();
    return on;
  }
  void decide() {
    const int before = chosen_;
    chosen_ = many_ < 0.95 * one_ ? available_ : 1;  // more threads must pay to be kept
    manyMean_ = many_ / (trial_ / 2);
    trial_ = kTrialCalls;
    nextHold_ = chosen_ == before ? std::min(2 * nextHold_, kLongestHold) : kShortestHold;
    hold_ = nextHold_;
  }
  void restart(int hold) {
    nextHold_ = hold;
    trial_ = 0;
    one_ = many_ = 0;
  }

  bool adaptive_ = true;
  int available_ = 0;
  int chosen_ = 1;
  int trial_ = 0;              ///< calls of the current trial so far (kTrialCalls: decided)
  double one_ = 0, many_ = 0;  ///< sums of the trial's calls on one thread and on all [s]
  double manyMean_ = 0;        ///< the trial's mean call on all threads [s]
  int hold_ = 0, nextHold_ = kShortestHold;
};

}  // namespace ancf
