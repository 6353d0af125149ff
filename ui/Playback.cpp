// The playback of a run (Playback.hpp).
#include "Playback.hpp"

#include <algorithm>

#include "Manipulation.hpp"

namespace ancf::ui {

size_t Playback::historyBound(int dofs) {
  const size_t bytes = sizeof(Snapshot) + 8 * static_cast<size_t>(dofs);
  return std::clamp<size_t>((256u << 20) / bytes, 100, 20000);  // about 256 MB
}

bool Playback::append(const std::vector<SnapshotPtr>& fresh) {
  for (const SnapshotPtr& s : fresh) history_.push_back(s);
  if (history_.size() <= maxHistory_) return false;
  std::vector<SnapshotPtr> kept;  // every second one goes; the first and the newest stay
  for (size_t i = 0; i < history_.size(); i += 2) kept.push_back(history_[i]);
  if (kept.back() != history_.back()) kept.push_back(history_.back());
  history_.swap(kept);
  if (!following) shown = std::min(shown / 2, newestIndex());
  return true;
}

void Playback::clear() {
  history_.clear();
  following = true;
  replaying = false;
  shown = -1;
}

void Playback::restartClock(Clock::time_point now) {
  clockStart_ = now;
  clockT0_ = shown >= 0 && shown <= newestIndex() ? history_[static_cast<size_t>(shown)]->t
             : history_.empty()                   ? 0.0
                                                  : history_.back()->t;
}

int Playback::clockIndex(Clock::time_point now) const {
  std::vector<double> times(history_.size());
  for (size_t k = 0; k < history_.size(); ++k) times[k] = history_[k]->t;
  const double elapsed = std::chrono::duration<double>(now - clockStart_).count();
  return playbackIndex(times, clockT0_, speed > 0 ? speed : 1.0, elapsed);
}

bool Playback::clockDrives(bool computing) const {
  return following && !history_.empty() && (replaying || (speed > 0 && computing));
}

void Playback::scrub(int i, Clock::time_point now) {
  following = i == newestIndex();
  replaying = false;
  shown = std::clamp(i, 0, std::max(0, newestIndex()));
  restartClock(now);
}

bool Playback::scrubbedBack() const { return !history_.empty() && shown >= 0 && shown < newestIndex(); }

bool Playback::behindAtEnd(bool paused) const {
  return following && speed > 0 && !paused && !history_.empty() && shown < newestIndex();  // −1: none shown yet
}

}  // namespace ancf::ui
