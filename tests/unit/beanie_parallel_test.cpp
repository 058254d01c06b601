// parallelFor: every index once, results independent of the thread count, errors rethrown.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

#include "sim/parallel.h"

using ambient::sim::parallelFor;

TEST(BeanieParallel, EveryIndexOnceOnAnyThreadCount) {
  for (int jobs : {0, 1, 2, 5}) {
    std::vector<std::atomic<int>> hits(37);
    int last_done = 0, calls = 0;
    parallelFor(37, jobs, [&](int i) { hits[i]++; },
                [&](int done, int total) {
                  EXPECT_EQ(total, 37);
                  EXPECT_EQ(done, last_done + 1);  // called under the mutex, in order
                  last_done = done;
                  ++calls;
                });
    for (int i = 0; i < 37; ++i) EXPECT_EQ(hits[i].load(), 1) << "jobs " << jobs << " i " << i;
    EXPECT_EQ(calls, 37);
  }
  parallelFor(0, 2, [](int) { FAIL(); });
}

TEST(BeanieParallel, LowestFailingIndexIsRethrown) {
  auto run = [](int jobs) {
    try {
      parallelFor(20, jobs, [](int i) {
        if (i == 3 || i == 11) throw std::runtime_error("index " + std::to_string(i));
      });
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_EQ(run(1), "index 3");
  EXPECT_EQ(run(2), "index 3");
}
