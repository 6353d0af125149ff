// Disk space held back for the last word of a run. A run that fills its disk with its own output
// must still leave summary.json saying "output failed: … no space left on device": the run
// writes DIR/.ancf-reserve (32 KiB of real blocks) when it starts and removes it just before
// it writes summary.json, however it ends. A folder without that much room is refused up front.
#pragma once
#include <string>

namespace ancf {

class SpaceReserve {
 public:
  static constexpr long kBytes = 32 * 1024;
  /// Throws std::runtime_error ("cannot write into DIR: …") where the reserve cannot be written.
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
