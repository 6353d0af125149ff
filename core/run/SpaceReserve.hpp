// Disk space held back for the last word of a run. A run that fills its disk with its own output
// must still leave summary.json saying "output failed: … no space left on device": the run
// writes DIR/.ancf-reserve (64 KiB of real blocks) when it starts and removes it just before
// it writes summary.json, however it ends.
#pragma once
#include <string>

namespace ancf {

class SpaceReserve {
 public:
  static constexpr long kBytes = 64 * 1024;
  /// Best effort: on a disk already too full for the reserve, the run's first write fails
  /// and says so.
  explicit SpaceReserve(std::string dir);
  ~SpaceReserve() { release(); }
  SpaceReserve(const SpaceReserve&) = delete;
  SpaceReserve& operator=(const SpaceReserve&) = delete;
  /// Gives the space back (removes the file); idempotent.
  void release() noexcept;
  bool held() const { return held_; }

 private:
  std::string path_;
  bool held_ = false;
};

}  // namespace ancf
