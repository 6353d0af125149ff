// A shared_ptr that one thread publishes and another reads: store() and load() copy the pointer
// under a mutex held for that copy only (never while the value is made or used). In place of
// std::atomic<std::shared_ptr>: libstdc++ 12's version unlocks its internal spin lock with a
// relaxed store after a load, so that a load and the next store are not ordered by the C++
// memory model (ThreadSanitizer reports the race; docs/reliability.md).
#pragma once
#include <memory>
#include <mutex>

namespace ancf::ui {

template <class T>
class SharedSlot {
 public:
  void store(std::shared_ptr<T> p) {
    std::lock_guard<std::mutex> lock(mutex_);
    value_.swap(p);  // the old value is released after the lock, below
  }
  std::shared_ptr<T> load() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return value_;
  }

 private:
  mutable std::mutex mutex_;
  std::shared_ptr<T> value_;
};

}  // namespace ancf::ui
