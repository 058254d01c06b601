// Exact-pixel OSMesa checks of polylines, arrows, rasters, determinism and multisampling.
#include <gtest/gtest.h>

#include <cmath>

#include "pixel_frame.h"
#include "render/offscreen_renderer.h"

namespace ambient::render {
namespace {

using namespace pixel_test;


const uint8_t* px(const image::Image& img, int x, int y) { return img.pixel(x, y); }
bool isWhite(const image::Image& img, int x, int y) {
  const uint8_t* p = px(img, x, y);
  return p[0] == 255 && p[1] == 255 && p[2] == 255;
}
bool isRed(const image::Image& img, int x, int y) {
  const uint8_t* p = px(img, x, y);
  return p[0] == 255 && p[1] == 0 && p[2] == 0;
}

// a horizontal 4 px line centred on image row 23 (world y = 24.5)
viz::Polyline horizontal() {
  viz::Polyline l;
  l.points = {{8, 24.5f}, {56, 24.5f}};
  l.color = kRed;
  l.width_px = 4;
  return l;
}

TEST(Strokes, PolylineInteriorEdgeAndOutside) {
  viz::Frame f = pixelFrame();
  f.panels[0].items.push_back(horizontal());
  image::Image img = renderer().draw(f);
  // rows 22..24 are within 1 px of the centre: full colour
  for (int y : {22, 23, 24}) EXPECT_TRUE(isRed(img, 32, y)) << y;
  // rows 21 and 25 are 2 px from the centre, on the edge: strictly between
  for (int y : {21, 25}) {
    const uint8_t g = px(img, 32, y)[1];
    EXPECT_GT(g, 0) << y;
    EXPECT_LT(g, 255) << y;
  }
  // 3 px beyond the half width (2 px) is background
  EXPECT_TRUE(isWhite(img, 32, 23 - 5));
  EXPECT_TRUE(isWhite(img, 32, 23 + 5));
  // round caps reach 2 px past the end points, not 4
  EXPECT_TRUE(isRed(img, 56, 23));
  EXPECT_TRUE(isWhite(img, 59, 23));
}

TEST(Strokes, TranslucentPolylineDoesNotDoubleDarkenAtJoins) {
  // many short collinear segments overlap at every join; one blend everywhere
  viz::Frame f = pixelFrame();
  viz::Polyline l = horizontal();
  l.points.clear();
  for (int i = 0; i <= 24; ++i) l.points.push_back({8.0f + 2 * i, 24.5f});
  l.color = {0, 0, 0, 0.5f};
  f.panels[0].items.push_back(l);
  image::Image img = renderer().draw(f);
  for (int x = 10; x < 54; ++x) {
    const int v = px(img, x, 23)[0];
    ASSERT_GE(v, 127) << x;
    ASSERT_LE(v, 128) << x;
  }
}

TEST(Strokes, DashesAlternate) {
  viz::Frame f = pixelFrame();
  viz::Polyline l = horizontal();
  l.width_px = 2;
  l.dash_px = 4;
  f.panels[0].items.push_back(l);
  image::Image img = renderer().draw(f);
  // walk the centre row: dash, gap, dash ... each about 4 px
  int changes = 0;
  bool previous = !isWhite(img, 10, 23);
  for (int x = 10; x < 54; ++x) {
    const bool on = !isWhite(img, x, 23);
    if (on != previous) ++changes;
    previous = on;
  }
  EXPECT_GE(changes, 8);
  EXPECT_LE(changes, 12);
}

TEST(Strokes, PerVertexColoursInterpolate) {
  viz::Frame f = pixelFrame();
  viz::Polyline l = horizontal();
  l.colors = {{1, 0, 0, 1}, {0, 0, 1, 1}};
  f.panels[0].items.push_back(l);
  image::Image img = renderer().draw(f);
  EXPECT_GT(px(img, 10, 23)[0], 200);
  EXPECT_LT(px(img, 10, 23)[2], 60);
  EXPECT_LT(px(img, 54, 23)[0], 60);
  EXPECT_GT(px(img, 54, 23)[2], 200);
}

// bounding box of non-white pixels
struct Box {
  int x0 = 1 << 20, y0 = 1 << 20, x1 = -1, y1 = -1;
};
Box inked(const image::Image& img) {
  Box b;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (!isWhite(img, x, y)) {
        b.x0 = std::min(b.x0, x);
        b.y0 = std::min(b.y0, y);
        b.x1 = std::max(b.x1, x);
        b.y1 = std::max(b.y1, y);
      }
  return b;
}

TEST(Strokes, ArrowsPointTheRightWay) {
  // base at image (24, 24), 16 px long; the tip side has ink, nothing behind the tail
  struct Case {
    viz::Vec2 dir;
    int tip_x, tip_y, tail_x, tail_y;
  };
  for (const Case& c : {Case{{1, 0}, 38, 24, 21, 24}, Case{{-1, 0}, 9, 24, 26, 24},
                        Case{{0, 1}, 24, 9, 24, 26}, Case{{0, -1}, 24, 38, 24, 21}}) {
    viz::Frame f = pixelFrame();
    viz::ArrowField field;
    field.arrows.push_back({{24, 24}, c.dir, kRed});
    field.length = 16;
    field.shaft_px = 2;
    field.head_px = 6;
    f.panels[0].items.push_back(field);
    image::Image img = renderer().draw(f);
    EXPECT_FALSE(isWhite(img, c.tip_x, c.tip_y)) << c.dir.x << "," << c.dir.y;
    EXPECT_TRUE(isWhite(img, c.tail_x, c.tail_y)) << c.dir.x << "," << c.dir.y;
    const Box b = inked(img);
    EXPECT_LE(b.x1 - b.x0, c.dir.x != 0 ? 18 : 8);
    EXPECT_LE(b.y1 - b.y0, c.dir.y != 0 ? 18 : 8);
  }
}

TEST(Strokes, ArrowHeadIsWiderThanShaft) {
  viz::Frame f = pixelFrame();
  viz::ArrowField field;
  field.arrows.push_back({{8, 24.5f}, {1, 0}, kRed});
  field.length = 40;
  field.shaft_px = 2;
  field.head_px = 10;
  f.panels[0].items.push_back(field);
  image::Image img = renderer().draw(f);
  auto height = [&](int x) {
    int n = 0;
    for (int y = 0; y < kH; ++y) n += !isWhite(img, x, y);
    return n;
  };
  EXPECT_LE(height(20), 3);   // shaft
  EXPECT_GE(height(40), 6);   // head, 2 px past its base (8 px wide there)
  EXPECT_TRUE(isWhite(img, 50, 23));  // beyond the tip at x = 48
}

TEST(Strokes, RasterTexelsLandInPlace) {
  // 2x2 texels over the whole image; texel row 0 is the top
  viz::Frame f = pixelFrame();
  viz::Raster r;
  r.where = {0, kW, 0, kH};
  r.width = r.height = 2;
  r.texels = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {0, 0, 0, 1}};
  f.panels[0].items.push_back(r);
  image::Image img = renderer().draw(f);
  EXPECT_TRUE(isRed(img, 2, 2));
  EXPECT_GT(px(img, 61, 2)[1], 250);
  EXPECT_GT(px(img, 2, 45)[2], 250);
  EXPECT_LT(px(img, 61, 45)[0], 5);
}

// a busy frame touching every pass
viz::Frame busyFrame() {
  viz::Frame f = pixelFrame();
  viz::Panel& p = f.panels[0];
  viz::Polyline trail;
  for (int i = 0; i < 50; ++i)
    trail.points.push_back({32 + 20 * std::cos(i * 0.3f), 24 + 15 * std::sin(i * 0.2f)});
  trail.color = {0, 0.3f, 0.8f, 0.6f};
  p.items.push_back(trail);
  p.items.push_back(viz::Polygon{{{4, 4}, {20, 6}, {12, 20}}, {0.2f, 0.7f, 0.1f, 0.8f}});
  p.items.push_back(viz::Disc{{40, 30}, 5, false, kRed, {0, 0, 0, 1}, 1.5f});
  viz::ArrowField field;
  for (int i = 0; i < 20; ++i)
    field.arrows.push_back({{3.0f * i, 40}, {std::cos(i * 0.5f), std::sin(i * 0.5f)}, {0, 0, 0, 1}});
  field.length = 5;
  p.items.push_back(field);
  f.overlay = {true, "t", {"a = 1"}, {1, 0}, 12};
  return f;
}

TEST(Strokes, SameFrameGivesIdenticalBytes) {
  const viz::Frame f = busyFrame();
  image::Image a = renderer().draw(f);
  image::Image b = renderer().draw(f);
  OffscreenRenderer other(RenderOptions{kW, kH, 0});
  image::Image c = other.draw(f);
  EXPECT_EQ(a.rgba, b.rgba);
  EXPECT_EQ(a.rgba, c.rgba);
}

TEST(Strokes, StencilMarksCarryOverFramesWithoutChangingPixels) {
  // stencil references continue from frame to frame (no per-frame stencil clear) and start
  // over, with a clear, after 255. Exactly 255 marks a frame is the hard case: each frame
  // reuses the previous frame's references at the same places, so a wrap without its clear
  // would leave the strokes undrawn. Every image must equal a fresh renderer's.
  viz::Frame f = pixelFrame();
  for (int k = 0; k < 255; ++k) {
    const float x = 2 + (k % 17) * 3.5f, y = 2 + (k / 17) * 3.0f;
    viz::Polyline l;
    l.points = {{x, y}, {x + 5, y + 3}, {x + 1, y + 4}};  // a join: blended once, not twice
    l.color = {0, 0, 1, 0.3f};
    l.width_px = 2;
    f.panels[0].items.push_back(l);
  }
  OffscreenRenderer fresh(RenderOptions{kW, kH, 0});
  const image::Image want = fresh.draw(f);
  OffscreenRenderer reused(RenderOptions{kW, kH, 0});
  for (int frame = 0; frame < 4; ++frame)
    ASSERT_EQ(reused.draw(f).rgba, want.rgba) << "frame " << frame;
}

TEST(Strokes, MultisampledSquareIsExactInsideAndOutside) {
  OffscreenRenderer msaa(RenderOptions{kW, kH, 4});
  viz::Frame f = pixelFrame();
  f.panels[0].items.push_back(viz::Polygon{{{10, 8}, {30, 8}, {30, 28}, {10, 28}}, kRed});
  image::Image img = msaa.draw(f);
  EXPECT_TRUE(isRed(img, 11, 21));
  EXPECT_TRUE(isRed(img, 28, 38));
  EXPECT_TRUE(isWhite(img, 8, 20));
  EXPECT_TRUE(isWhite(img, 31, 40));
  EXPECT_GT(msaa.lastDrawMs(), 0);
}

}  // namespace
}  // namespace ambient::render
