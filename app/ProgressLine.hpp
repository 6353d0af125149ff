// A progress line on stderr, shown only when stderr is a terminal, at most 10 times a second.
#pragma once
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

namespace ancf {

class ProgressLine {
 public:
  explicit ProgressLine(bool on = true) : on_(on && isatty(2)) {}
  void show(const std::string& line) {
    if (!on_) return;
    const auto now = std::chrono::steady_clock::now();
    if (shown_ && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    std::fprintf(stderr, "\r%-78s", line.c_str());
    std::fflush(stderr);
    shown_ = true;
  }
  void done() {
    if (on_ && shown_) std::fprintf(stderr, "\n");
    shown_ = false;
  }

 private:
  bool on_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace ancf
