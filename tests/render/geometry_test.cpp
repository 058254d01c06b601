// Exact-pixel OSMesa checks of the geometry passes: clear, polygons, discs, panels, polylines.
#include <gtest/gtest.h>

#include <cstdlib>

#include "pixel_frame.h"
#include "render/frame_batch.h"
#include "render/offscreen_renderer.h"

namespace ambient::render {
namespace {

using namespace pixel_test;


bool is(const image::Image& img, int x, int y, int r, int g, int b) {
  const uint8_t* p = img.pixel(x, y);
  return p[0] == r && p[1] == g && p[2] == b && p[3] == 255;
}
bool isWhite(const image::Image& img, int x, int y) { return is(img, x, y, 255, 255, 255); }
bool isRed(const image::Image& img, int x, int y) { return is(img, x, y, 255, 0, 0); }

TEST(Geometry, ClearColourReadsBackExactly) {
  viz::Frame f = pixelFrame();
  f.background = {51 / 255.0f, 102 / 255.0f, 153 / 255.0f, 1};
  image::Image img = renderer().draw(f);
  ASSERT_EQ(img.width, kW);
  ASSERT_EQ(img.height, kH);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) ASSERT_TRUE(is(img, x, y, 51, 102, 153)) << x << "," << y;
}

TEST(Geometry, AxisAlignedSquareCoversExactlyItsPixels) {
  // world x in [10, 30], y in [8, 28] -> columns 10..29, image rows 48-28=20 .. 48-8-1=39
  for (bool clockwise : {false, true}) {
    viz::Frame f = pixelFrame();
    viz::Polygon sq{{{10, 8}, {30, 8}, {30, 28}, {10, 28}}, kRed};
    if (clockwise) std::reverse(sq.points.begin(), sq.points.end());
    f.panels[0].items.push_back(sq);
    image::Image img = renderer().draw(f);
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        const bool inside = x >= 10 && x < 30 && y >= 20 && y < 40;
        ASSERT_TRUE(inside ? isRed(img, x, y) : isWhite(img, x, y))
            << x << "," << y << " clockwise=" << clockwise;
      }
  }
}

TEST(Geometry, ConcavePolygonHasSolidInteriorAndSoftEdge) {
  // an L shape with a slanted edge: interior exact, far outside white, some edge pixels mixed
  viz::Frame f = pixelFrame();
  f.panels[0].items.push_back(viz::Polygon{{{8, 8}, {40, 8}, {40, 20}, {20, 20}, {14, 40}, {8, 40}}, kRed});
  image::Image img = renderer().draw(f);
  EXPECT_TRUE(isRed(img, 10, 30));   // world (10.5, 17.5)
  EXPECT_TRUE(isRed(img, 35, 35));   // world (35.5, 12.5)
  EXPECT_TRUE(isWhite(img, 30, 15));  // world (30.5, 32.5): the notch of the L
  EXPECT_TRUE(isWhite(img, 50, 40));
  int mixed = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const uint8_t* p = img.pixel(x, y);
      if (p[0] == 255 && p[1] > 0 && p[1] < 255) ++mixed;
    }
  EXPECT_GE(mixed, 6);  // the slanted edge is anti-aliased (outer half-pixel ramp)
}

TEST(Geometry, TranslucentPolygonBlendsOnceEverywhere) {
  // no pixel (edge or seam between triangles) may be darker than a single blend
  viz::Frame f = pixelFrame();
  f.panels[0].items.push_back(
      viz::Polygon{{{5, 5}, {50, 9}, {58, 40}, {30, 25}, {12, 44}}, {0, 0, 0, 0.5f}});
  image::Image img = renderer().draw(f);
  int darkest = 255;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) darkest = std::min<int>(darkest, img.pixel(x, y)[0]);
  EXPECT_GE(darkest, 127);
  EXPECT_LE(darkest, 128);
}

TEST(Geometry, OpaqueOutlineHidesTheFeatherItReplaces) {
  // a slanted polygon followed by its opaque closed outline (2.5 px): the batch leaves out the
  // polygon's feather, and the pixels are those with the feather (kept when anything else
  // comes between the two)
  const viz::Polygon body{{{8.3f, 6.2f}, {52.7f, 12.9f}, {44.1f, 41.6f}, {15.4f, 35.2f}},
                         {0.2f, 0.5f, 0.9f, 0.6f}};
  viz::Polyline outline;
  outline.points = body.points;
  outline.closed = true;
  outline.color = {0.1f, 0.2f, 0.4f, 1};
  outline.width_px = 2.5f;
  viz::Frame hidden = pixelFrame(), kept = pixelFrame();
  hidden.panels[0].items = {body, outline};
  kept.panels[0].items = {body, viz::Polyline{}, outline};
  FrameBatch a, b;
  a.build(hidden);
  b.build(kept);
  EXPECT_EQ(b.capsules.size() - a.capsules.size(), body.points.size() * kCapsuleFloats);
  EXPECT_EQ(renderer().draw(hidden).rgba, renderer().draw(kept).rgba);

  // thinner, translucent or dashed outlines, or other points: the feather stays
  for (int variant = 0; variant < 4; ++variant) {
    viz::Polyline o = outline;
    if (variant == 0) o.width_px = 2.0f;
    if (variant == 1) o.color.a = 0.9f;
    if (variant == 2) o.dash_px = 3;
    if (variant == 3) o.points[2].x += 0.25f;
    viz::Frame g = pixelFrame();
    g.panels[0].items = {body, o};
    FrameBatch c;
    c.build(g);
    EXPECT_EQ(c.capsules.size(), (body.points.size() + o.points.size()) * kCapsuleFloats) << variant;
  }
}

TEST(Geometry, DiscNearTopLeftReadsBackTopLeft) {
  // world (5, 43) is 5 px from the left and 5 px from the top
  viz::Frame f = pixelFrame();
  f.panels[0].items.push_back(viz::Disc{{5.5f, 42.5f}, 3, true, kRed});
  image::Image img = renderer().draw(f);
  EXPECT_TRUE(isRed(img, 5, 5));
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      if (x > 10 || y > 10) {
        ASSERT_TRUE(isWhite(img, x, y)) << x << "," << y;
      }
}

TEST(Geometry, DiscOutlineRingAndFill) {
  viz::Frame f = pixelFrame();
  // radius 12 world units (= px here), 3 px blue ring inside the edge
  f.panels[0].items.push_back(viz::Disc{{32, 24}, 12, false, kRed, {0, 0, 1, 1}, 3});
  image::Image img = renderer().draw(f);
  EXPECT_TRUE(isRed(img, 32, 24));
  EXPECT_TRUE(is(img, 32 + 10, 24, 0, 0, 255));  // centre at 10.5 px: inside the ring
  EXPECT_TRUE(isWhite(img, 32 + 13, 24));
}

TEST(Geometry, PanelViewportRestrictsDrawing) {
  // a huge polygon in a top-right quarter panel covers that quarter only
  viz::Frame f = pixelFrame();
  viz::Panel p;
  p.viewport = {32, 0, 32, 24};
  p.world = {-1, 1, -1, 1};
  p.items.push_back(viz::Polygon{{{-5, -5}, {5, -5}, {5, 5}, {-5, 5}}, kRed});
  f.panels = {p};
  image::Image img = renderer().draw(f);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const bool inside = x >= 32 && y < 24;
      ASSERT_TRUE(inside ? isRed(img, x, y) : isWhite(img, x, y)) << x << "," << y;
    }
}

TEST(Geometry, PanelMapsWorldAndFillsBackground) {
  // world (0.5, 0.5) of a [0,1]^2 panel in the bottom-left quarter is its centre pixel
  viz::Frame f = pixelFrame();
  viz::Panel p;
  p.viewport = {0, 24, 32, 24};
  p.world = {0, 1, 0, 1};
  p.background = {0, 0, 1, 1};
  p.items.push_back(viz::Disc{{0.5f, 0.5f}, 2, true, kRed});
  f.panels = {p};
  image::Image img = renderer().draw(f);
  EXPECT_TRUE(isRed(img, 16, 36));
  EXPECT_TRUE(is(img, 1, 25, 0, 0, 255));
  EXPECT_TRUE(is(img, 31, 47, 0, 0, 255));
  EXPECT_TRUE(isWhite(img, 32, 36));
  EXPECT_TRUE(isWhite(img, 16, 23));
}

TEST(Geometry, FullFramePanelBackgroundIsTheClearColour) {
  // an opaque first panel over the whole frame replaces the frame's background (FrameBatch
  // turns it into the clear colour, no fill); a later panel's background is still drawn
  viz::Frame f = pixelFrame();
  f.panels[0].background = {0, 0, 1, 1};
  viz::Panel inset;
  inset.viewport = {40, 0, 24, 16};
  inset.world = {0, 1, 0, 1};
  inset.background = {0, 1, 0, 1};
  f.panels.push_back(inset);
  FrameBatch batch;
  batch.build(f);
  EXPECT_EQ(batch.clear_color.b, 1.0f);
  EXPECT_EQ(batch.fills.size(), 6u * kFillFloats);  // the inset's two triangles only
  image::Image img = renderer().draw(f);
  EXPECT_TRUE(is(img, 0, 0, 0, 0, 255));
  EXPECT_TRUE(is(img, 39, 47, 0, 0, 255));
  EXPECT_TRUE(is(img, 50, 8, 0, 255, 0));
}

TEST(Geometry, UnclippedPanelDrawsOutsideItsViewport) {
  viz::Frame f = pixelFrame();
  viz::Panel p;
  p.viewport = {16, 12, 32, 24};
  p.world = {0, 32, 0, 24};
  p.clip = false;
  p.items.push_back(viz::Disc{{-4, 12}, 3, true, kRed});  // 4 px left of the viewport
  f.panels = {p};
  image::Image img = renderer().draw(f);
  EXPECT_TRUE(isRed(img, 12, 24));
}

TEST(Geometry, WrongFrameSizeThrows) {
  viz::Frame f = pixelFrame();
  f.width = kW + 1;
  EXPECT_THROW(renderer().draw(f), RenderError);
}

}  // namespace
}  // namespace ambient::render
