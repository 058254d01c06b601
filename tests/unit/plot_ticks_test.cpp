// Tick positions (1-2-5 steps, log decades) and tick labels of plot axes.
#include <gtest/gtest.h>

#include <cmath>

#include "viz/plot.h"

namespace ambient::viz {
namespace {

// the step's mantissa is 1, 2 or 5
bool niceStep(double step) {
  const double m = step / std::pow(10.0, std::floor(std::log10(step) + 1e-12));
  return std::abs(m - 1) < 1e-9 || std::abs(m - 2) < 1e-9 || std::abs(m - 5) < 1e-9;
}

TEST(NiceTicks, LinearStepsAreOneTwoFiveAndCoverTheRange) {
  const std::pair<double, double> ranges[] = {{0, 1},      {0, 3},          {-2.7, 13.1}, {1e-4, 7e-4},
                                              {1234, 98765}, {-0.013, 0.002}, {5, -5},      {0.9, 1.1}};
  for (auto [lo, hi] : ranges) {
    SCOPED_TRACE(testing::Message() << "[" << lo << ", " << hi << "]");
    const std::vector<double> t = niceTicks(lo, hi, false);
    ASSERT_GE(t.size(), 3u);
    EXPECT_LE(t.size(), 8u);
    const double step = t[1] - t[0];
    EXPECT_TRUE(niceStep(step)) << step;
    for (size_t i = 1; i < t.size(); ++i) EXPECT_NEAR(t[i] - t[i - 1], step, 1e-9 * step);
    for (double v : t) EXPECT_NEAR(v / step, std::round(v / step), 1e-6);   // multiples of the step
    // inside the range and no further than a step from either end
    const double a = std::min(lo, hi), b = std::max(lo, hi);
    EXPECT_GE(t.front(), a - 1e-9 * step);
    EXPECT_LE(t.back(), b + 1e-9 * step);
    EXPECT_LT(t.front() - a, step);
    EXPECT_LT(b - t.back(), step);
  }
}

TEST(NiceTicks, MaxTicksIsHonoured) {
  for (int n = 2; n <= 8; ++n) {
    const std::vector<double> t = niceTicks(0, 1, false, n);
    EXPECT_LE(static_cast<int>(t.size()), n);
    EXPECT_GE(t.size(), 1u);
  }
  EXPECT_EQ(niceTicks(0, 1, false).size(), 6u);   // 0, 0.2, ..., 1: the finest step within 8
}

TEST(NiceTicks, LogTicksAtDecades) {
  const std::vector<double> t = niceTicks(0.01, 1000, true);
  ASSERT_EQ(t.size(), 6u);
  for (size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(std::log10(t[i]), -2.0 + i, 1e-12);

  // a huge range keeps decades, evenly strided, at most max_ticks
  const std::vector<double> wide = niceTicks(1e-20, 1e20, true);
  ASSERT_GE(wide.size(), 2u);
  EXPECT_LE(wide.size(), 8u);
  const double stride = std::log10(wide[1]) - std::log10(wide[0]);
  for (size_t i = 0; i < wide.size(); ++i) {
    const double e = std::log10(wide[i]);
    EXPECT_NEAR(e, std::round(e), 1e-9);
    if (i > 0) {
      EXPECT_NEAR(e - std::log10(wide[i - 1]), stride, 1e-9);
    }
  }
}

TEST(NiceTicks, ShortLogRangeUsesOneTwoFive) {
  const std::vector<double> t = niceTicks(1.5, 30, true);
  const std::vector<double> expected = {2, 5, 10, 20};
  ASSERT_EQ(t.size(), expected.size());
  for (size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(t[i], expected[i], 1e-9);
}

TEST(NiceTicks, DegenerateInputs) {
  EXPECT_TRUE(niceTicks(-1, 10, true).empty());
  EXPECT_TRUE(niceTicks(NAN, 1, false).empty());
  EXPECT_EQ(niceTicks(3, 3, false).size(), 1u);
}

TEST(MinorLogTicks, TwoToNinePerDecade) {
  const std::vector<double> t = minorLogTicks(1, 100);
  ASSERT_EQ(t.size(), 16u);
  EXPECT_NEAR(t.front(), 2, 1e-12);
  EXPECT_NEAR(t[7], 9, 1e-12);
  EXPECT_NEAR(t.back(), 90, 1e-9);
  EXPECT_TRUE(minorLogTicks(1e-20, 1e20).empty());
}

TEST(TickLabel, LinearDecimalsFollowTheStep) {
  EXPECT_EQ(tickLabel(0.5, 0.5, false), "0.5");
  EXPECT_EQ(tickLabel(1, 1, false), "1");
  EXPECT_EQ(tickLabel(1, 0.5, false), "1.0");
  EXPECT_EQ(tickLabel(0, 0.2, false), "0.0");
  EXPECT_EQ(tickLabel(1e-17, 0.1, false), "0.0");      // rounding noise is not "-0.0"
  EXPECT_EQ(tickLabel(-2.5, 0.5, false), "\u22122.5");  // Unicode minus
  EXPECT_EQ(tickLabel(0.05, 0.01, false), "0.05");
  EXPECT_EQ(tickLabel(400, 200, false), "400");
}

TEST(TickLabel, ScientificForTinyStepsAndHugeValues) {
  EXPECT_EQ(tickLabel(1e-3, 1e-4, false), "1e-3");
  EXPECT_EQ(tickLabel(2.5e-4, 5e-5, false), "2.5e-4");
  EXPECT_EQ(tickLabel(250000, 50000, false), "2.5e5");
  EXPECT_EQ(tickLabel(-3e6, 1e6, false), "\u22123e6");
}

TEST(TickLabel, LogDecadesAsSuperscripts) {
  EXPECT_EQ(tickLabel(1000, 0, true), "10\u00B3");
  EXPECT_EQ(tickLabel(0.01, 0, true), "10\u207B\u00B2");
  EXPECT_EQ(tickLabel(1, 0, true), "10\u2070");
  EXPECT_EQ(tickLabel(1e15, 0, true), "10\u00B9\u2075");
  EXPECT_EQ(tickLabel(20, 0, true), "20");
  EXPECT_EQ(tickLabel(0.2, 0, true), "0.2");
}

}  // namespace
}  // namespace ambient::viz
