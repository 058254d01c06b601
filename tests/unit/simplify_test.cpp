// keepVisiblePoints: dropped points stay within the tolerance of the segment that replaces
// them, and what matters to the eye (ends, corners, turning points, peaks) is kept.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "viz/simplify.h"

namespace ambient::viz {
namespace {

// distance from p to the segment a-b (px)
float toSegment(viz::Vec2 p, viz::Vec2 a, viz::Vec2 b) {
  const float dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  float t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0;
  t = std::clamp(t, 0.0f, 1.0f);
  return std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy);
}

// the largest distance of a dropped point from the kept segment spanning it
float worstDeviation(const std::vector<viz::Vec2>& pts, const std::vector<int>& kept) {
  float worst = 0;
  for (size_t s = 0; s + 1 < kept.size(); ++s)
    for (int i = kept[s] + 1; i < kept[s + 1]; ++i)
      worst = std::max(worst, toSegment(pts[i], pts[kept[s]], pts[kept[s + 1]]));
  return worst;
}

std::vector<int> simplify(const std::vector<viz::Vec2>& pts, float tol) {
  std::vector<int> kept;
  keepVisiblePoints(pts, tol, kept);
  return kept;
}

TEST(Simplify, CurvesStayWithinTheToleranceAndKeepTheirEnds) {
  // a wiggle sampled every ~0.8 px, like a trail
  std::vector<viz::Vec2> pts;
  for (int i = 0; i < 1200; ++i) {
    const float t = i * 0.01f;
    pts.push_back({100 + 80 * t, 300 + 40 * std::sin(2 * t)});
  }
  for (float tol : {0.01f, 0.1f, 1.0f}) {
    const std::vector<int> kept = simplify(pts, tol);
    ASSERT_GE(kept.size(), 2u);
    EXPECT_EQ(kept.front(), 0);
    EXPECT_EQ(kept.back(), 1199);
    EXPECT_TRUE(std::is_sorted(kept.begin(), kept.end()));
    EXPECT_LE(worstDeviation(pts, kept), tol * 1.001f) << tol;
    EXPECT_LT(kept.size(), pts.size()) << tol;
  }
  // at 0.01 px it still drops most of them
  EXPECT_LT(simplify(pts, 0.01f).size(), pts.size() / 2);
}

TEST(Simplify, AStraightRunIsOneSegmentAndCornersStay) {
  std::vector<viz::Vec2> pts;
  for (int i = 0; i <= 100; ++i) pts.push_back({float(i), 5});
  for (int i = 1; i <= 100; ++i) pts.push_back({100, 5.0f + i});
  EXPECT_EQ(simplify(pts, 0.01f), (std::vector<int>{0, 100, 200}));
}

TEST(Simplify, TurningBackAlongTheSameLineKeepsTheTurn) {
  // out to x = 50 and back to x = 20: the far point is within 0 px of the line, but not of
  // the segment that would skip it
  std::vector<viz::Vec2> pts;
  for (int i = 0; i <= 50; ++i) pts.push_back({float(i), 0});
  for (int i = 49; i >= 20; --i) pts.push_back({float(i), 0});
  const std::vector<int> kept = simplify(pts, 0.01f);
  EXPECT_NE(std::find(kept.begin(), kept.end(), 50), kept.end());
  EXPECT_LE(worstDeviation(pts, kept), 0.01f);
}

TEST(Simplify, PeaksSurvive) {
  // a narrow spike one sample wide, as in a plotted momentum
  std::vector<viz::Vec2> pts;
  for (int i = 0; i <= 40; ++i) pts.push_back({float(i), i == 20 ? 30.0f : 0.0f});
  const std::vector<int> kept = simplify(pts, 0.01f);
  EXPECT_NE(std::find(kept.begin(), kept.end(), 20), kept.end());
  EXPECT_EQ(kept, (std::vector<int>{0, 19, 20, 21, 40}));
}

TEST(Simplify, RepeatedAndTinyInputs) {
  EXPECT_TRUE(simplify({}, 0.01f).empty());
  EXPECT_EQ(simplify({{1, 1}}, 0.01f), (std::vector<int>{0}));
  EXPECT_EQ(simplify({{1, 1}, {1, 1}, {1, 1}}, 0.01f), (std::vector<int>{0, 2}));
  // duplicates inside a straight run are dropped, the run is kept whole
  EXPECT_EQ(simplify({{0, 0}, {5, 0}, {5, 0}, {10, 0}}, 0.01f), (std::vector<int>{0, 3}));
}

}  // namespace
}  // namespace ambient::viz
