// One H.264 client's frames (web/frame_chain.h): nothing before the first IDR, deltas in order
// after it, a full chain dropped with an IDR asked for and nothing until it arrives, an IDR
// replacing what waits, and a reset (a codec change) waiting for an IDR again.
#include <gtest/gtest.h>

#include <vector>

#include "web/frame_chain.h"

using namespace ambient::web;

namespace {

std::shared_ptr<const EncodedFrame> frame(uint32_t number, bool key) {
  auto f = std::make_shared<EncodedFrame>();
  f->number = number;
  f->key = key;
  f->h264 = std::make_shared<const std::string>("x");
  return f;
}

std::vector<uint32_t> drain(FrameChain& chain) {
  std::vector<uint32_t> out;
  while (auto f = chain.take()) out.push_back(f->number);
  return out;
}

}  // namespace

TEST(FrameChain, DeltasWaitForTheFirstIdrThenGoInOrder) {
  FrameChain chain(4);
  EXPECT_EQ(chain.put(frame(1, false)).dropped, 1);
  EXPECT_EQ(chain.size(), 0u);
  EXPECT_EQ(chain.put(frame(2, true)).dropped, 0);
  chain.put(frame(3, false));
  chain.put(frame(4, false));
  EXPECT_EQ(drain(chain), (std::vector<uint32_t>{2, 3, 4}));
}

TEST(FrameChain, AFullChainIsDroppedUntilTheIdrItAsksFor) {
  FrameChain chain(3);
  chain.put(frame(1, true));
  chain.put(frame(2, false));
  chain.put(frame(3, false));
  const FrameChain::Put full = chain.put(frame(4, false));
  EXPECT_TRUE(full.want_key);
  EXPECT_EQ(full.dropped, 4);  // the three waiting and this one
  EXPECT_EQ(chain.size(), 0u);
  // deltas after the break are dropped without asking again
  const FrameChain::Put after = chain.put(frame(5, false));
  EXPECT_FALSE(after.want_key);
  EXPECT_EQ(after.dropped, 1);
  chain.put(frame(6, true));
  chain.put(frame(7, false));
  EXPECT_EQ(drain(chain), (std::vector<uint32_t>{6, 7}));
}

TEST(FrameChain, AnIdrReplacesWhatWaits) {
  FrameChain chain(4);
  chain.put(frame(1, true));
  chain.put(frame(2, false));
  EXPECT_EQ(chain.put(frame(3, true)).dropped, 2);
  EXPECT_EQ(drain(chain), (std::vector<uint32_t>{3}));
}

TEST(FrameChain, SentFramesMakeRoomAndAResetWaitsForAnIdr) {
  FrameChain chain(2);
  chain.put(frame(1, true));
  for (uint32_t n = 2; n < 10; ++n) {
    drain(chain);  // the client keeps up
    EXPECT_FALSE(chain.put(frame(n, false)).want_key) << n;
  }
  chain.reset();
  EXPECT_EQ(chain.size(), 0u);
  EXPECT_EQ(chain.put(frame(10, false)).dropped, 1);
  chain.put(frame(11, true));
  EXPECT_EQ(drain(chain), (std::vector<uint32_t>{11}));
}
