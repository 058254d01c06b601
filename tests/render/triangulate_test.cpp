// Ear clipping (no GL): triangles tile the polygon exactly, either winding.
#include <gtest/gtest.h>

#include <cmath>

#include "render/triangulate.h"

namespace ambient::render {
namespace {

double area(const std::vector<viz::Vec2>& p) {
  double a = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const viz::Vec2 &u = p[i], &v = p[(i + 1) % p.size()];
    a += static_cast<double>(u.x) * v.y - static_cast<double>(v.x) * u.y;
  }
  return 0.5 * a;
}

// sum of |triangle areas|; equals the polygon area only if the triangles do not overlap
double triangleArea(const std::vector<viz::Vec2>& p, const std::vector<int>& tris) {
  double sum = 0;
  for (size_t i = 0; i + 2 < tris.size(); i += 3)
    sum += std::abs(area({p[tris[i]], p[tris[i + 1]], p[tris[i + 2]]}));
  return sum;
}

TEST(Triangulate, ConcavePolygonsBothWindings) {
  std::vector<viz::Vec2> star;
  for (int i = 0; i < 10; ++i) {
    const double r = i % 2 ? 0.4 : 1.0, a = i * 0.6283185307;
    star.push_back({static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a))});
  }
  const std::vector<viz::Vec2> comb{{0, 0}, {5, 0}, {5, 3}, {4, 3}, {4, 1}, {3, 1},
                                    {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};
  for (std::vector<viz::Vec2> poly : {star, comb}) {
    for (int pass = 0; pass < 2; ++pass) {
      const std::vector<int> tris = triangulate(poly);
      EXPECT_EQ(tris.size(), 3 * (poly.size() - 2));
      EXPECT_NEAR(triangleArea(poly, tris), std::abs(area(poly)), 1e-5);
      std::reverse(poly.begin(), poly.end());
    }
  }
}

TEST(Triangulate, IgnoresClosingPointDuplicatesAndDegenerates) {
  const std::vector<viz::Vec2> square{{0, 0}, {1, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
  const std::vector<int> tris = triangulate(square);
  EXPECT_EQ(tris.size(), 6u);
  EXPECT_NEAR(triangleArea(square, tris), 1.0, 1e-6);
  EXPECT_TRUE(triangulate({{0, 0}, {1, 1}}).empty());
  EXPECT_TRUE(triangulate({{0, 0}, {1, 1}, {2, 2}}).empty());
}

}  // namespace
}  // namespace ambient::render
