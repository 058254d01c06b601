// viz::History: samples in time order for frames at any t, and its memory policy.
#include <gtest/gtest.h>

#include "viz/history.h"

namespace ambient::viz {
namespace {

struct S {
  double t;
  int id;
};

TEST(History, KeepsTimeOrderWhateverTheOrderOfAdding) {
  History<S> h;
  h.add({2.0, 2});
  h.add({0.5, 0});
  h.add({1.0, 1});
  ASSERT_EQ(h.size(), 3u);
  EXPECT_EQ(h[0].id, 0);
  EXPECT_EQ(h[1].id, 1);
  EXPECT_EQ(h[2].id, 2);
  EXPECT_DOUBLE_EQ(h.lastTime(), 2.0);
  // samples up to t, from t, and at exactly t
  EXPECT_EQ(h.countUpTo(1.0), 2u);
  EXPECT_EQ(h.countUpTo(0.9), 1u);
  EXPECT_EQ(h.firstFrom(1.0), 1u);
  EXPECT_EQ(h.firstFrom(1.1), 2u);
  ASSERT_NE(h.at(1.0), nullptr);
  EXPECT_EQ(h.at(1.0)->id, 1);
  EXPECT_EQ(h.at(1.5), nullptr);
}

TEST(History, KeepsEverySampleAtTheSameTime) {
  History<S> h;
  h.add({0, 0});
  h.add({0, 1});
  EXPECT_EQ(h.size(), 2u);
  EXPECT_EQ(h.countUpTo(0), 2u);
  EXPECT_EQ(h.at(0)->id, 1);  // the last added
}

TEST(History, ThinsTheOlderHalfWhenFull) {
  History<S> h(8);
  for (int i = 0; i < 100; ++i) h.add({double(i), i});
  EXPECT_LE(h.size(), 8u);  // bounded
  EXPECT_EQ(h[0].id, 0);    // the start of the run is kept
  // the newest samples are never thinned: the last ones are consecutive
  const size_t n = h.size();
  EXPECT_EQ(h[n - 1].id, 99);
  EXPECT_EQ(h[n - 2].id, 98);
  EXPECT_EQ(h[n - 3].id, 97);
  for (size_t i = 1; i < n; ++i) EXPECT_LT(h[i - 1].t, h[i].t);
}

}  // namespace
}  // namespace ambient::viz
