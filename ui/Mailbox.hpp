// The path of the GUI's events to the solver's thread (pulls, live edits): post() appends from
// the GUI thread (an event that replaces(newer, older) the last one not yet taken takes its
// place, so that a fast mouse or a spin box does not queue up); the worker checks pending()
// between two steps, an atomic load, and takes the lock only when something is there: no lock
// is held on the compute path while nothing is posted.
#pragma once
#include <atomic>
#include <mutex>
#include <vector>

namespace ancf::ui {

template <class T>
class Mailbox {
 public:
  void post(const T& r) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!queue_.empty() && replaces(r, queue_.back())) queue_.back() = r;
    else queue_.push_back(r);
    pending_.store(true, std::memory_order_release);
  }
  bool pending() const { return pending_.load(std::memory_order_acquire); }
  std::vector<T> take() {
    std::vector<T> out;
    std::lock_guard<std::mutex> lock(mutex_);
    out.swap(queue_);
    pending_.store(false, std::memory_order_release);
    return out;
  }
  void clear() { take(); }

 private:
  std::atomic<bool> pending_{false};
  std::mutex mutex_;
  std::vector<T> queue_;
};

}  // namespace ancf::ui
