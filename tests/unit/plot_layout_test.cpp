// Figure layout: panel rectangles and the figure title.
#include <gtest/gtest.h>

#include "viz/figure_layout.h"

namespace ambient::viz {
namespace {

bool overlap(const PixelRect& a, const PixelRect& b) {
  return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

TEST(LayoutPanels, DisjointRectsInsideTheImageBelowTheTitle) {
  const int w = 801, h = 599;
  const float title = 30;
  const std::vector<PixelRect> r = layoutPanels(w, h, 5, 2, title);
  ASSERT_EQ(r.size(), 5u);
  for (size_t i = 0; i < r.size(); ++i) {
    EXPECT_GE(r[i].x, 0);
    EXPECT_GE(r[i].y, title);
    EXPECT_LE(r[i].x + r[i].w, w);
    EXPECT_LE(r[i].y + r[i].h, h);
    EXPECT_GT(r[i].w, 0.4f * w);   // two columns with small gutters
    EXPECT_GT(r[i].h, 0.25f * h);  // three rows
    for (size_t j = 0; j < i; ++j) EXPECT_FALSE(overlap(r[i], r[j])) << i << " and " << j;
  }
  // row by row: 0 and 1 share a row, 2 is below 0
  EXPECT_EQ(r[0].y, r[1].y);
  EXPECT_LT(r[0].x, r[1].x);
  EXPECT_GT(r[2].y, r[0].y);
  EXPECT_EQ(r[2].x, r[0].x);
}

TEST(LayoutPanels, ZeroColumnsIsOneRow) {
  const std::vector<PixelRect> r = layoutPanels(900, 300, 3, 0, 0);
  ASSERT_EQ(r.size(), 3u);
  for (const PixelRect& p : r) {
    EXPECT_EQ(p.y, 0);
    EXPECT_EQ(p.h, 300);
  }
  EXPECT_FALSE(overlap(r[0], r[1]));
  EXPECT_FALSE(overlap(r[1], r[2]));
  EXPECT_TRUE(layoutPanels(900, 300, 0, 0, 0).empty());
}

TEST(FigureTitle, CentredTextAtTheTop) {
  Frame f;
  f.width = 800;
  f.height = 600;
  addFigureTitle(f, "Sweep", 2.0f);
  ASSERT_EQ(f.panels.size(), 1u);
  ASSERT_EQ(f.panels[0].items.size(), 1u);
  const Text& t = std::get<Text>(f.panels[0].items[0]);
  EXPECT_EQ(t.text, "Sweep");
  EXPECT_TRUE(t.pos_px);
  EXPECT_NEAR(t.size_px, figureTitlePx(2.0f), 1e-6);
  EXPECT_LT(t.pos.y + t.size_px, 1.6f * figureTitlePx(2.0f));   // inside the band layoutPanels leaves
  EXPECT_FALSE(f.panels[0].clip);
  addFigureTitle(f, "", 2.0f);
  EXPECT_EQ(f.panels.size(), 1u);
}

}  // namespace
}  // namespace ambient::viz
