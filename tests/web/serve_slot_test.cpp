// Back-pressure (src/frontend/latest_slot.h): a slow consumer gets the newest value, never a queue;
// what it missed is counted; a waiting consumer wakes for a value and times out without one.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "frontend/latest_slot.h"

using ambient::frontend::LatestSlot;

TEST(ServeSlot, ASlowConsumerGetsTheNewestValueOnly) {
  LatestSlot<int> slot;
  EXPECT_FALSE(slot.put(1));
  EXPECT_TRUE(slot.put(2));  // replaces 1, which nobody took
  EXPECT_TRUE(slot.put(3));
  EXPECT_EQ(slot.dropped(), 2);
  EXPECT_EQ(slot.take(), 3);
  EXPECT_FALSE(slot.take().has_value());  // one value, not a queue
  EXPECT_TRUE(slot.empty());
  EXPECT_FALSE(slot.put(4));  // the slot was empty: nothing dropped
  EXPECT_EQ(slot.dropped(), 2);
}

TEST(ServeSlot, AProducerFasterThanItsConsumerNeverQueues) {
  // 2000 frames put while a consumer takes one now and then: each take is newer than the last,
  // the last value is never lost, and everything not taken was counted as dropped
  LatestSlot<int> slot;
  std::vector<int> taken;
  std::thread consumer([&] {
    for (;;) {
      auto v = slot.wait(std::chrono::milliseconds(200));
      if (!v) break;
      taken.push_back(*v);
      if (*v == 2000) break;
      std::this_thread::sleep_for(std::chrono::microseconds(300));
    }
  });
  for (int i = 1; i <= 2000; ++i) {
    slot.put(i);
    if (i % 100 == 0) std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  consumer.join();
  ASSERT_FALSE(taken.empty());
  EXPECT_EQ(taken.back(), 2000);
  for (size_t i = 1; i < taken.size(); ++i) EXPECT_GT(taken[i], taken[i - 1]);
  EXPECT_EQ(slot.dropped() + static_cast<long>(taken.size()), 2000);
  EXPECT_LT(taken.size(), 2000u);  // the consumer was slower: frames were skipped, not queued
}

TEST(ServeSlot, WaitTimesOutWhenNothingComes) {
  LatestSlot<int> slot;
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_FALSE(slot.wait(std::chrono::milliseconds(30)).has_value());
  EXPECT_GE(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(25));
}
