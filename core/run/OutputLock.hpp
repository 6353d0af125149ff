// One run at a time in an output folder: DIR/.ancf-lock holds the process id and the scene of
// the run that writes there, created exclusively (O_EXCL) and removed when the run ends. A
// second run into the same folder is refused with a sentence naming the first; a lock left by
// a run that no longer exists (killed) is taken over.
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
};

}  // namespace ancf
