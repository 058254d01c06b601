// The cairo drawer of viz::Frame, rasterized through a cairo image surface: where each kind
// of item lands, in pixels the GL renderer would use (frame_batch.cpp, shaders/).
#include <gtest/gtest.h>

#include <cmath>

#include "pixel_frames.h"
#include "vector/raster_frame.h"

namespace ambient::vector {
namespace {

constexpr int kW = 120, kH = 80;
const viz::Color kBlack{0, 0, 0, 1};

viz::Frame pixelFrame() { return testing::pixelFrame(kW, kH); }

// how dark a pixel is, 0 (white) .. 1 (black), from its red channel
double ink(const image::Image& img, int x, int y) { return 1.0 - img.pixel(x, y)[0] / 255.0; }

double columnInk(const image::Image& img, int x) {
  double sum = 0;
  for (int y = 0; y < img.height; ++y) sum += ink(img, x, y);
  return sum;
}

// pixels more than 10 % inked
testing::InkBox inked(const image::Image& img) { return testing::inkBox(img, 230); }

viz::Polyline line(std::vector<viz::Vec2> pts, float width_px) {
  viz::Polyline l;
  l.points = std::move(pts);
  l.color = kBlack;
  l.width_px = width_px;
  return l;
}

TEST(FramePainter, LineLandsWhereItsPointsMapWithItsWidth) {
  // world y = 50 is pixel row 80 - 50 = 30 from the top; 4 px wide, round caps 2 px long
  viz::Frame f = pixelFrame();
  f.panels[0].items.push_back(line({{20, 50}, {100, 50}}, 4));
  const image::Image img = rasterizeFrame(f);
  EXPECT_NEAR(columnInk(img, 60), 4.0, 0.05);  // the width, in ink per column
  EXPECT_GT(ink(img, 60, 28), 0.99);
  EXPECT_GT(ink(img, 60, 31), 0.99);
  EXPECT_LT(ink(img, 60, 26), 0.01);
  EXPECT_LT(ink(img, 60, 33), 0.01);
  const testing::InkBox b = inked(img);
  EXPECT_EQ(b.x0, 18);  // the cap reaches 2 px before the first point
  EXPECT_EQ(b.x1, 101);
}

TEST(FramePainter, PanelClipsGeometryToItsViewport) {
  viz::Frame f = pixelFrame();
  viz::Panel& p = f.panels[0];
  p.viewport = {30, 10, 40, 40};  // px
  p.world = {0, 40, 0, 40};
  p.items.push_back(line({{-100, 20}, {200, 20}}, 3));
  const testing::InkBox b = inked(rasterizeFrame(f));
  EXPECT_EQ(b.x0, 30);
  EXPECT_EQ(b.x1, 69);
}

TEST(FramePainter, DashesAlternateByTheDashLength) {
  viz::Frame f = pixelFrame();
  viz::Polyline l = line({{10, 40}, {110, 40}}, 2);
  l.dash_px = 10;
  f.panels[0].items.push_back(l);
  const image::Image img = rasterizeFrame(f);
  // on over [10, 20), off over [20, 30), on again from 30 (pixel centres inside each run)
  EXPECT_GT(columnInk(img, 15), 1.9);
  EXPECT_LT(columnInk(img, 25), 0.01);
  EXPECT_GT(columnInk(img, 35), 1.9);
  EXPECT_LT(columnInk(img, 45), 0.01);
}

TEST(FramePainter, DiscHasItsFillInsideAndItsRingAtTheEdge) {
  viz::Frame f = pixelFrame();
  viz::Disc d;
  d.center = {60, 40};
  d.radius = 20;
  d.radius_px = true;
  d.fill = {1, 0, 0, 1};
  d.outline = {0, 0, 1, 1};
  d.outline_px = 4;
  f.panels[0].items.push_back(d);
  const image::Image img = rasterizeFrame(f);
  const uint8_t* centre = img.pixel(60, 40);
  EXPECT_EQ(centre[0], 255);
  EXPECT_EQ(centre[2], 0);
  const uint8_t* ring = img.pixel(60 + 18, 40);  // 2 px inside the edge: in the ring
  EXPECT_EQ(ring[0], 0);
  EXPECT_EQ(ring[2], 255);
  const uint8_t* outside = img.pixel(60 + 22, 40);
  EXPECT_EQ(outside[0], 255);
  EXPECT_EQ(outside[1], 255);
}

TEST(FramePainter, ArrowPointsAlongItsDirectionWithTheHeadAtTheTip) {
  viz::Frame f = pixelFrame();
  viz::ArrowField field;
  field.length = 60;
  field.shaft_px = 2;
  field.head_px = 12;
  field.arrows.push_back({{30, 40}, {1, 0}, kBlack});
  f.panels[0].items.push_back(field);
  const image::Image img = rasterizeFrame(f);
  const testing::InkBox b = inked(img);
  EXPECT_NEAR(b.x0, 30, 1);
  EXPECT_NEAR(b.x1, 89, 1);
  EXPECT_NEAR(columnInk(img, 50), 2.0, 0.05);       // the shaft
  // the head: from the neck at 78 to the tip at 90, 2 x 0.4 x 12 px wide at the neck
  EXPECT_NEAR(columnInk(img, 79), 2 * 4.8 * (90 - 79.5) / 12, 0.3);
}

TEST(FramePainter, RasterRowZeroIsAtTheTop) {
  viz::Frame f = pixelFrame();
  viz::Raster r;
  r.where = {20, 60, 20, 60};  // world: pixel rows 20..60 from the top
  r.width = 1;
  r.height = 2;
  r.texels = {{1, 0, 0, 1}, {0, 0, 1, 1}};
  f.panels[0].items.push_back(r);
  const image::Image img = rasterizeFrame(f);
  EXPECT_EQ(img.pixel(40, 22)[0], 255);  // top texel: red
  EXPECT_EQ(img.pixel(40, 22)[2], 0);
  EXPECT_EQ(img.pixel(40, 57)[2], 255);  // bottom texel: blue
  EXPECT_EQ(img.pixel(40, 57)[0], 0);
  EXPECT_EQ(img.pixel(10, 40)[1], 255);  // outside: the white background
}

viz::Text label(const char* s, viz::Vec2 pos, bool vertical) {
  viz::Text t;
  t.text = s;
  t.pos = pos;
  t.pos_px = true;
  t.size_px = 20;
  t.color = kBlack;
  t.vertical = vertical;
  return t;
}

TEST(FramePainter, TextInkStaysInItsBoxAndTurnsWhenVertical) {
  // "Hd": cap height and ascender reach near the top of the 20 px line, no descender
  viz::Frame f = pixelFrame();
  f.panels[0].items.push_back(label("Hd", {20, 30}, false));
  const testing::InkBox h = inked(rasterizeFrame(f));
  EXPECT_GE(h.x0, 20);
  EXPECT_LE(h.x1, 20 + 30);
  EXPECT_GE(h.y0, 30);
  EXPECT_LE(h.y1, 30 + 20);
  EXPECT_GT(h.x1 - h.x0, 15);

  // the same box turned 90° counter-clockwise about the anchor (its top-left corner): the ink
  // then lies above the anchor, left of x = 20 + 20
  viz::Frame g = pixelFrame();
  g.panels[0].items.push_back(label("Hd", {20, 70}, true));
  const testing::InkBox v = inked(rasterizeFrame(g));
  EXPECT_NEAR(v.x1 - v.x0, h.y1 - h.y0, 1);
  EXPECT_NEAR(v.y1 - v.y0, h.x1 - h.x0, 1);
  EXPECT_NEAR(v.x0 - 20, h.y0 - 30, 1);
  EXPECT_NEAR(70 - v.y1, h.x0 - 20, 1);
}

}  // namespace
}  // namespace ambient::vector
