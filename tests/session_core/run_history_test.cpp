// The session's history: each row stored once (inside its sample), reads that do not hold the
// simulation's lock, and a cap in bytes that a long session stays under.
#include <gtest/gtest.h>

#include <chrono>
#include <future>
#include <thread>

#include "core_driver.h"

namespace ambient::viewer {
namespace {

using namespace testing;

Sample sampleAt(double t, int columns = 8) {
  Sample s;
  s.t = t;
  s.row.assign(columns, t);
  return s;
}

TEST(RunHistory, EachRowIsTheSamplesOwn) {
  RunHistory h;
  h.reset(1);
  for (int k = 0; k < 5; ++k) ASSERT_TRUE(h.append(1, sampleAt(k)));
  h.read([&](const HistoryData& d) {
    ASSERT_EQ(d.rows.size(), 5u);
    for (size_t i = 0; i < d.rows.size(); ++i) {
      EXPECT_EQ(&d.rows[i], &d.samples[i].row);  // the same storage, not a copy
      EXPECT_EQ(d.rows[i][0], static_cast<double>(i));
    }
  });
  EXPECT_FALSE(h.append(0, sampleAt(9)));  // a stale generation
}

TEST(RunHistory, ASampleIsAppendedWhileAReaderBuildsFromTheHistory) {
  // inside read(), the simulation's thread appends: that needs the lock, so the read must not hold it
  RunHistory h;
  h.reset(1);
  ASSERT_TRUE(h.append(1, sampleAt(0)));
  // (the future outlives the read: were the lock held, the append would finish after it)
  std::future<bool> done;
  bool appended_during_read = false;
  h.read([&](const HistoryData& d) {
    EXPECT_EQ(d.samples.size(), 1u);
    done = std::async(std::launch::async, [&] { return h.append(1, sampleAt(1)); });
    appended_during_read = done.wait_for(std::chrono::seconds(30)) == std::future_status::ready;
    EXPECT_EQ(d.samples.size(), 1u);  // the reader's samples stay as they were until its next read
  });
  EXPECT_TRUE(appended_during_read);
  EXPECT_TRUE(done.get());
  h.read([&](const HistoryData& d) { EXPECT_EQ(d.samples.size(), 2u); });
}

TEST(RunHistory, PastItsCapTheOldestSamplesAreDropped) {
  const size_t one = RunHistory::bytesOf(sampleAt(0));
  RunHistory h(40 * one);
  h.reset(1);
  for (int k = 0; k < 1000; ++k) {
    ASSERT_TRUE(h.append(1, sampleAt(k)));
    ASSERT_LE(h.status().bytes, h.capBytes());
    if (k % 7 == 0) h.read([](const HistoryData&) {});  // the reader takes samples now and then
  }
  const HistoryStatus st = h.status();
  EXPECT_EQ(st.samples, 1000);
  EXPECT_GT(st.dropped, 900);
  h.read([&](const HistoryData& d) {
    // what is left: the newest samples in order, sample i of them being sample dropped + i
    ASSERT_EQ(static_cast<long>(d.samples.size()), st.samples - st.dropped);
    size_t bytes = 0;
    for (size_t i = 0; i < d.samples.size(); ++i) {
      EXPECT_EQ(d.samples[i].t, static_cast<double>(st.dropped + static_cast<long>(i)));
      bytes += RunHistory::bytesOf(d.samples[i]);
    }
    EXPECT_EQ(bytes, d.status.bytes);
    EXPECT_LE(bytes, h.capBytes());
  });
}

TEST(RunHistory, ABranchKeepsTheSamplesBeforeIt) {
  RunHistory h;
  h.reset(1);
  for (int k = 0; k < 10; ++k) ASSERT_TRUE(h.append(1, sampleAt(k)));
  h.branch(2, 4);
  EXPECT_EQ(h.status().kept, 4);
  EXPECT_FALSE(h.append(1, sampleAt(10)));
  ASSERT_TRUE(h.append(2, sampleAt(40)));
  h.read([&](const HistoryData& d) {
    ASSERT_EQ(d.samples.size(), 5u);
    EXPECT_EQ(d.samples[3].t, 3);
    EXPECT_EQ(d.samples[4].t, 40);
  });
  h.refuseBranch(2);
  h.read([&](const HistoryData& d) {
    EXPECT_TRUE(d.samples.empty());
    EXPECT_TRUE(d.status.branch_refused);
  });
}

TEST(SessionCoreHistory, ALongSessionStaysUnderItsCapAndStillShowsThePlayhead) {
  // a run ten times the scene's length in a history that holds a small part of it
  SessionOptions o = options("beanie_passive.toml", {"simulate.t_end=300.0"});
  o.history_bytes = 256 * 1024;  // 256 KiB
  SessionCore c(o);
  ASSERT_TRUE(c.waitForSimulation(300));
  const HistoryStatus st = c.status();
  EXPECT_EQ(st.error, "");
  EXPECT_GT(st.dropped, 0);
  EXPECT_LE(st.bytes, o.history_bytes);
  size_t bytes = 0;
  c.history().read([&](const HistoryData& h) {
    for (const Sample& s : h.samples) bytes += RunHistory::bytesOf(s);
    EXPECT_EQ(static_cast<long>(h.samples.size()), h.status.samples - h.status.dropped);
  });
  EXPECT_LE(bytes, o.history_bytes);
  // the end of the run is still there to show; the start is gone and the frame says the oldest
  c.playback().seek(300);
  ASSERT_TRUE(c.pictureFrame(320, 180));
  EXPECT_NEAR(shownTime(c), 300, c.playback().timeline().sampleInterval());
  c.playback().seek(0);
  ASSERT_TRUE(c.pictureFrame(320, 180));
  EXPECT_EQ(c.shownSample(), st.dropped);
}

}  // namespace
}  // namespace ambient::viewer
