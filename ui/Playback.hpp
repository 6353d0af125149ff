// The playback of a run in the window, without a widget: the stored snapshots (bounded: past the
// bound every second one is dropped, the first and the newest kept, so that the whole run stays
// scrubbable at a coarser spacing), the snapshot shown and whether the view follows the newest,
// the clock of a playback at a multiple of real time (or a replay of a finished run), and what
// the time slider does. MainWindow (ui/MainWindowPlay.cpp) wires it to the slider, the speed box
// and the worker.
#pragma once
#include <chrono>
#include <memory>
#include <vector>

#include "SolverWorker.hpp"

namespace ancf::ui {

class Playback {
 public:
  using Clock = std::chrono::steady_clock;
  using SnapshotPtr = std::shared_ptr<const Snapshot>;

  explicit Playback(size_t maxHistory = 2000) : maxHistory_(maxHistory) {}
  /// The bound that keeps the history at about 256 MB for a model of `dofs` coordinates (100 to
  /// 20 000 snapshots).
  static size_t historyBound(int dofs);
  size_t maxHistory() const { return maxHistory_; }

  const std::vector<SnapshotPtr>& history() const { return history_; }
  bool empty() const { return history_.empty(); }
  /// Index of the newest snapshot (−1: none).
  int newestIndex() const { return static_cast<int>(history_.size()) - 1; }
  /// Append snapshots (in time order); past the bound every second one goes, the first and the
  /// newest stay, and a snapshot shown while not following moves with its time. True where the
  /// history was thinned (the plots redraw from it then).
  bool append(const std::vector<SnapshotPtr>& fresh);
  /// Forget the run: no snapshot, following, no replay, the shape shown (−1).
  void clear();

  /// 0: as fast as the run computes (the newest snapshot), else the multiple of real time.
  double speed = 0;
  bool following = true;   ///< the view shows the newest snapshot (or the clock's) as they come
  bool replaying = false;  ///< playing a finished run's history back on the clock
  int shown = -1;          ///< the snapshot on screen, −1: the edited shape

  /// The clock starts now at the snapshot shown (the newest where none is, 0 without any).
  void restartClock(Clock::time_point now);
  /// The snapshot the clock has reached at `now` (playbackIndex, at speed 1 for "as computed").
  int clockIndex(Clock::time_point now) const;
  /// Whether the clock picks the snapshot shown: following, with snapshots, and replaying or
  /// playing at a multiple of real time while the run computes.
  bool clockDrives(bool computing) const;
  /// The slider moved to i: the view holds there, following again at the right end; a replay stops.
  void scrub(int i, Clock::time_point now);
  /// A snapshot before the newest is shown (Play on a finished run then replays from it).
  bool scrubbedBack() const;
  /// The run just ended: whether the playback is behind it at a multiple of real time, so that
  /// it goes on to the end on the same clock as a replay (paused: the run was paused).
  bool behindAtEnd(bool paused) const;

 private:
  size_t maxHistory_;
  std::vector<SnapshotPtr> history_;
  Clock::time_point clockStart_{};
  double clockT0_ = 0;
};

}  // namespace ancf::ui
