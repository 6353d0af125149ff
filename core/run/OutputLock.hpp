// One run at a time in an output folder: an flock() on DIR/.ancf-lock, held for the run and
// released by the kernel however the process ends; the file names the process and scene that
// hold it. A second run into the same folder is refused with a sentence naming the first.
#pragma once
#include <string>

namespace ancf {

class OutputLock {
 public:
  /// Throws std::runtime_error where another live run holds dir, or the lock cannot be made.
  OutputLock(const std::string& dir, const std::string& what);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace ancf
