// Which HTTP connections are let in, and which make room (src/web/connection_table.h).
#include <gtest/gtest.h>

#include <vector>

#include "web/connection_table.h"

using namespace ambient::web;
using Clock = ConnectionTable::Clock;

TEST(ServeConnections, SlowClientsMakeRoomForANewOneOldestFirst) {
  ConnectionTable table(4, 3);
  std::vector<uint64_t> closed;
  const auto t0 = Clock::now();
  std::vector<uint64_t> slow;
  // three slow clients of one address, waiting for their header since t0, t0+1, t0+2 s
  for (int i = 0; i < 3; ++i) {
    const uint64_t id = table.admit("10.0.0.1", t0 + std::chrono::seconds(i));
    ASSERT_NE(id, 0u);
    table.setCloser(id, [&closed, id] { closed.push_back(id); });
    slow.push_back(id);
  }
  // a fourth from that address: its oldest waiting one makes room
  const uint64_t fourth = table.admit("10.0.0.1", t0 + std::chrono::seconds(3));
  EXPECT_NE(fourth, 0u);
  EXPECT_EQ(closed, std::vector<uint64_t>{slow[0]});
  EXPECT_EQ(table.from("10.0.0.1"), 3);
  EXPECT_EQ(table.evicted(), 1);
}

TEST(ServeConnections, BusyConnectionsAreNeverClosedAFullTableRefuses) {
  ConnectionTable table(2, 2);
  const uint64_t a = table.admit("a"), b = table.admit("b");
  ASSERT_NE(a, 0u);
  ASSERT_NE(b, 0u);
  // both have their request and are being answered (a download, say)
  table.setWaiting(a, false);
  table.setWaiting(b, false);
  EXPECT_EQ(table.admit("c"), 0u);
  EXPECT_EQ(table.refused(), 1);
  // one waits again (kept alive between requests): it makes room; a closed one frees its place
  table.setWaiting(b, true);
  const uint64_t c = table.admit("c");
  EXPECT_NE(c, 0u);
  EXPECT_EQ(table.size(), 2);
  table.remove(a);
  EXPECT_EQ(table.size(), 1);
  EXPECT_EQ(table.from("a"), 0);
  table.remove(a);  // twice: nothing
  EXPECT_EQ(table.size(), 1);
}

TEST(ServeConnections, OneAddressCannotTakeEveryPlace) {
  ConnectionTable table(6, 2);
  for (int i = 0; i < 2; ++i) {
    const uint64_t id = table.admit("attacker");
    table.setWaiting(id, false);  // busy: nothing of theirs can be closed
  }
  EXPECT_EQ(table.admit("attacker"), 0u);  // over the address's share
  EXPECT_NE(table.admit("page"), 0u);      // another address still gets in
}
