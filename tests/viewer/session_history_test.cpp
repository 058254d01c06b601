// A session whose history reached its cap tells the user, and still plays what it kept.
#include <gtest/gtest.h>

#include "session_driver.h"

namespace ambient::viewer {
namespace {

using namespace testing;

TEST(SessionHistory, AFullHistoryIsShownInThePlaybackPanel) {
  SessionOptions o = options("beanie_passive.toml", {"simulate.t_end=300.0"});
  o.history_bytes = 256 * 1024;  // 256 KiB
  Session s(o);
  ASSERT_TRUE(s.waitForSimulation(300));
  ASSERT_GT(s.status().dropped, 0);
  frames(s, 2);
  EXPECT_TRUE(s.widget("history.dropped"));
  // the kept end of the run draws, and differs from its start's picture
  s.playback().seek(300);
  const image::Image end = frames(s, 2);
  s.playback().seek(295);
  const image::Image before = frames(s, 2);
  EXPECT_GT(differingPixels(end, before), 10);
  EXPECT_NEAR(s.playback().timeline().sampleTime(s.shownSample()), 295, s.playback().timeline().sampleInterval());
}

TEST(SessionHistory, AHistoryUnderItsCapShowsNoSuchNote) {
  Session s(options("beanie_passive.toml"));
  ASSERT_TRUE(s.waitForSimulation(60));
  frames(s, 2);
  EXPECT_EQ(s.status().dropped, 0);
  EXPECT_FALSE(s.widget("history.dropped"));
}

}  // namespace
}  // namespace ambient::viewer
