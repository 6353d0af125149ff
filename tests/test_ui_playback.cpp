// The playback of a run without a window (ui/Playback.hpp): the bounded history's thinning, the
// clock at a multiple of real time from the snapshot shown, the slider's scrubbing, and when the
// clock drives the view.
#include <gtest/gtest.h>

#include "Playback.hpp"

using namespace ancf;
using namespace ancf::ui;

namespace {

std::vector<Playback::SnapshotPtr> snapshots(int from, int to, double dt) {
  std::vector<Playback::SnapshotPtr> out;
  for (int k = from; k < to; ++k) {
    auto s = std::make_shared<Snapshot>();
    s->serial = k + 1;
    s->t = k * dt;
    out.push_back(s);
  }
  return out;
}

std::vector<double> times(const Playback& p) {
  std::vector<double> t;
  for (const auto& s : p.history()) t.push_back(s->t);
  return t;
}

}  // namespace

TEST(Playback, PastItsBoundTheHistoryDropsEverySecondSnapshotKeepingTheFirstAndTheNewest) {
  Playback p(4);
  EXPECT_FALSE(p.append(snapshots(0, 4, 1.0)));
  EXPECT_EQ(times(p), (std::vector<double>{0, 1, 2, 3}));
  p.following = false;
  p.shown = 3;                                  // t = 3, held on screen
  EXPECT_TRUE(p.append(snapshots(4, 6, 1.0)));  // 6 > 4: 0, 2, 4 and the newest 5
  EXPECT_EQ(times(p), (std::vector<double>{0, 2, 4, 5}));
  EXPECT_EQ(p.shown, 1);  // the shown one moved with the thinning (t = 2, the one kept before it)
  p.following = true;
  EXPECT_TRUE(p.append(snapshots(6, 7, 1.0)));  // 5 > 4: 0, 4, 6
  EXPECT_EQ(times(p), (std::vector<double>{0, 4, 6}));
  EXPECT_EQ(p.shown, 1);  // following: the window shows the newest itself
  p.clear();
  EXPECT_TRUE(p.empty());
  EXPECT_EQ(p.shown, -1);
  EXPECT_TRUE(p.following);
  // About 256 MB: a small model keeps the most, a huge one the least.
  EXPECT_EQ(Playback::historyBound(48), 20000u);
  EXPECT_EQ(Playback::historyBound(100000000), 100u);
}

TEST(Playback, TheClockPlaysFromTheSnapshotShownAtTheChosenSpeed) {
  Playback p;
  p.append(snapshots(0, 21, 0.005));  // t = 0 … 0.1 s
  const auto t0 = Playback::Clock::now();
  p.speed = 1;
  p.scrub(2, t0);  // t = 0.01 s
  EXPECT_FALSE(p.following);
  EXPECT_TRUE(p.scrubbedBack());
  EXPECT_EQ(p.clockIndex(t0), 2);
  EXPECT_EQ(p.clockIndex(t0 + std::chrono::milliseconds(10)), 4);  // real time: 0.02 s
  p.speed = 0.1;
  EXPECT_EQ(p.clockIndex(t0 + std::chrono::milliseconds(100)), 4);  // ×0.1: 0.1 s of wall time is 0.01 s
  p.speed = 10;
  EXPECT_EQ(p.clockIndex(t0 + std::chrono::milliseconds(5)), 12);  // ×10: 0.05 s on
  EXPECT_EQ(p.clockIndex(t0 + std::chrono::seconds(5)), 20);       // past the end: the newest
  p.speed = 0;                                                     // as computed: a replay runs at real time
  EXPECT_EQ(p.clockIndex(t0 + std::chrono::milliseconds(10)), 4);
  p.scrub(20, t0);  // the right end: following again
  EXPECT_TRUE(p.following);
  EXPECT_FALSE(p.scrubbedBack());
}

TEST(Playback, TheClockDrivesTheViewOnlyWhenFollowingAtASpeedOrInAReplay) {
  Playback p;
  EXPECT_FALSE(p.clockDrives(true));  // nothing stored
  p.append(snapshots(0, 5, 0.01));
  p.speed = 0;
  EXPECT_FALSE(p.clockDrives(true));  // as computed: the newest is shown as it comes
  p.speed = 2;
  EXPECT_TRUE(p.clockDrives(true));
  EXPECT_FALSE(p.clockDrives(false));  // paused or finished: the clock holds…
  p.replaying = true;
  EXPECT_TRUE(p.clockDrives(false));  // …unless replaying
  p.following = false;
  EXPECT_FALSE(p.clockDrives(false));  // held by the slider
  // The run ends while a real-time playback is behind it: it goes on as a replay.
  p.following = true;
  p.replaying = false;
  p.shown = 2;
  EXPECT_TRUE(p.behindAtEnd(false));
  EXPECT_FALSE(p.behindAtEnd(true));
  p.shown = 4;
  EXPECT_FALSE(p.behindAtEnd(false));  // at the end already
  p.speed = 0;
  p.shown = 2;
  EXPECT_FALSE(p.behindAtEnd(false));
}
