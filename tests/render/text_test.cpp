// OSMesa checks of text items and the ImGui overlay: where ink lands, rotation, corners.
#include <gtest/gtest.h>

#include "render/offscreen_renderer.h"

namespace ambient::render {
namespace {

constexpr int kW = 200, kH = 120;

viz::Frame blankFrame() {
  viz::Frame f;
  f.width = kW;
  f.height = kH;
  f.background = {1, 1, 1, 1};
  viz::Panel p;
  p.viewport = {0, 0, kW, kH};
  p.world = {0, kW, 0, kH};
  f.panels.push_back(p);
  return f;
}

struct Box {
  int x0 = 1 << 20, y0 = 1 << 20, x1 = -1, y1 = -1, count = 0;
};
Box inked(const image::Image& img) {
  Box b;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const uint8_t* p = img.pixel(x, y);
      if (p[0] == 255 && p[1] == 255 && p[2] == 255) continue;
      b.x0 = std::min(b.x0, x);
      b.y0 = std::min(b.y0, y);
      b.x1 = std::max(b.x1, x);
      b.y1 = std::max(b.y1, y);
      ++b.count;
    }
  return b;
}

OffscreenRenderer& renderer() {
  static OffscreenRenderer r(RenderOptions{kW, kH, 0});
  return r;
}

viz::Text label(const char* s, viz::Vec2 pos, viz::Vec2 anchor) {
  viz::Text t;
  t.text = s;
  t.pos = pos;
  t.pos_px = true;
  t.size_px = 20;
  t.color = {0, 0, 0, 1};
  t.anchor = anchor;
  return t;
}

TEST(Text, InkStaysInsideTheTextBox) {
  viz::Frame f = blankFrame();
  f.panels[0].items.push_back(label("Hello", {20, 30}, {0, 0}));
  const Box b = inked(renderer().draw(f));
  ASSERT_GT(b.count, 40);
  EXPECT_GE(b.x0, 19);
  EXPECT_LE(b.x0, 24);
  EXPECT_GE(b.y0, 30);
  EXPECT_LE(b.y1, 30 + 21);
  EXPECT_GT(b.x1 - b.x0, 30);   // five glyphs of a 20 px font
  EXPECT_LT(b.x1 - b.x0, 80);
}

TEST(Text, AnchorBottomRightPutsTextAboveLeft) {
  viz::Frame f = blankFrame();
  f.panels[0].items.push_back(label("Hello", {150, 100}, {1, 1}));
  const Box b = inked(renderer().draw(f));
  ASSERT_GT(b.count, 40);
  EXPECT_LE(b.x1, 150);
  EXPECT_LE(b.y1, 100);
  EXPECT_GT(b.x0, 150 - 80);
  EXPECT_GT(b.y0, 100 - 22);
}

TEST(Text, WorldPositionFollowsThePanelMapping) {
  // world y = 90 with y up is image row 30
  viz::Frame f = blankFrame();
  viz::Text t = label("x", {100, 90}, {0.5f, 0.5f});
  t.pos_px = false;
  f.panels[0].items.push_back(t);
  const Box b = inked(renderer().draw(f));
  ASSERT_GT(b.count, 5);
  EXPECT_NEAR((b.x0 + b.x1) / 2.0, 100, 3);
  EXPECT_NEAR((b.y0 + b.y1) / 2.0, 30, 4);
}

TEST(Text, VerticalTextIsRotatedCounterClockwise) {
  // anchored top-left at (40, 100): the rotated box grows upwards and to the right
  viz::Frame f = blankFrame();
  viz::Text t = label("Hello world", {40, 100}, {0, 0});
  t.vertical = true;
  f.panels[0].items.push_back(t);
  const Box b = inked(renderer().draw(f));
  ASSERT_GT(b.count, 60);
  EXPECT_GT(b.y1 - b.y0, 2 * (b.x1 - b.x0));
  EXPECT_LE(b.y1, 101);
  EXPECT_GE(b.x0, 39);
  EXPECT_LE(b.x1, 40 + 22);
}

TEST(Text, TextIsDrawnOverGeometry) {
  viz::Frame f = blankFrame();
  f.panels[0].items.push_back(label("Hello", {20, 30}, {0, 0}));
  f.panels[0].items.push_back(viz::Polygon{{{0, 0}, {kW, 0}, {kW, kH}, {0, kH}}, {1, 0, 0, 1}});
  image::Image img = renderer().draw(f);
  int dark = 0;
  for (int y = 30; y < 52; ++y)
    for (int x = 20; x < 80; ++x) dark += img.pixel(x, y)[0] < 128;
  EXPECT_GT(dark, 20);
}

TEST(Text, OverlayDrawsInTheRequestedCorner) {
  for (viz::Vec2 corner : {viz::Vec2{0, 0}, viz::Vec2{1, 0}, viz::Vec2{0, 1}, viz::Vec2{1, 1}}) {
    viz::Frame f = blankFrame();
    f.overlay = {true, "State", {"t = 1.00 s"}, corner, 12};
    const Box b = inked(renderer().draw(f));
    ASSERT_GT(b.count, 100);
    const bool right = corner.x > 0.5f, bottom = corner.y > 0.5f;
    EXPECT_EQ(b.x0 > kW / 2, right) << corner.x << "," << corner.y;
    EXPECT_EQ(b.x1 < kW / 2, !right) << corner.x << "," << corner.y;
    EXPECT_EQ(b.y0 > kH / 2, bottom) << corner.x << "," << corner.y;
    EXPECT_EQ(b.y1 < kH / 2, !bottom) << corner.x << "," << corner.y;
  }
}

TEST(Text, OverlayIsTheSameOnItsFirstAndLaterFrames) {
  viz::Frame f = blankFrame();
  f.overlay = {true, "State", {"t = 1.00 s"}, {0, 0}, 14};
  OffscreenRenderer fresh(RenderOptions{kW, kH, 0});
  image::Image first = fresh.draw(f);
  image::Image second = fresh.draw(f);
  EXPECT_EQ(first.rgba, second.rgba);
}

}  // namespace
}  // namespace ambient::render
