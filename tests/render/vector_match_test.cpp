// The vector path against the GL renderer: the same Frame rasterized by cairo (as a PDF
// reader would draw the vector figure) and by OSMesa lands its text boxes and geometry on the
// same pixels.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "image/compare.h"
#include "pixel_frames.h"
#include "render/offscreen_renderer.h"
#include "vector/raster_frame.h"

namespace ambient::render {
namespace {

constexpr int kW = 320, kH = 200;

OffscreenRenderer& renderer() {
  static OffscreenRenderer r(RenderOptions{kW, kH, 0});
  return r;
}

// pixels darker than half: anti-aliasing differences stay out of the box
testing::InkBox inked(const image::Image& img) { return testing::inkBox(img, 128); }

struct TextCase {
  const char* text;
  float size_px;
  viz::Vec2 pos, anchor;
  bool vertical;
};

TEST(VectorMatch, TextBoxesCoincideWithTheGlRenderersAtEachLoadedSize) {
  // sizes served by different loaded ImGui sizes (13, 18, 24, 32, 44), anchors, rotation
  const TextCase cases[] = {
      {"Frequency (Hz)", 13, {20, 20}, {0, 0}, false},
      {"x_c, y_c = 0.5", 16, {160, 100}, {0.5f, 0.5f}, false},
      {"drive frequency ω", 20, {300, 180}, {1, 1}, false},
      {"mean speed ξ", 20, {40, 100}, {0.5f, 0}, true},
      {"Title 42", 30, {160, 40}, {0.5f, 0}, false},
      {"15", 40, {100, 150}, {1, 0.5f}, false},
  };
  for (const TextCase& c : cases) {
    viz::Frame f = testing::pixelFrame(kW, kH);
    viz::Text t;
    t.text = c.text;
    t.size_px = c.size_px;
    t.pos = c.pos;
    t.pos_px = true;
    t.anchor = c.anchor;
    t.vertical = c.vertical;
    f.panels[0].items.push_back(t);
    const testing::InkBox gl = inked(renderer().draw(f));
    const testing::InkBox cairo = inked(vector::rasterizeFrame(f));
    ASSERT_GE(gl.x1, 0) << c.text;
    EXPECT_NEAR(cairo.x0, gl.x0, 1) << c.text;
    EXPECT_NEAR(cairo.x1, gl.x1, 1) << c.text;
    EXPECT_NEAR(cairo.y0, gl.y0, 1) << c.text;
    EXPECT_NEAR(cairo.y1, gl.y1, 1) << c.text;
  }
}

TEST(VectorMatch, GeometryDrawsOnTheSamePixels) {
  viz::Frame f = testing::pixelFrame(kW, kH);
  auto& items = f.panels[0].items;
  viz::Polygon poly;
  poly.points = {{20, 20}, {140, 30}, {100, 120}, {60, 70}};
  poly.fill = {0.2f, 0.6f, 0.3f, 1};
  items.push_back(poly);
  viz::Polyline wave;
  for (int i = 0; i <= 60; ++i) wave.points.push_back({150 + 2.5f * i, 100 + 40 * std::sin(i * 0.2f)});
  wave.width_px = 3;
  wave.color = {0.1f, 0.2f, 0.8f, 1};
  items.push_back(wave);
  viz::Polyline dashed;
  dashed.points = {{10, 180}, {310, 180}};
  dashed.dash_px = 8;
  dashed.width_px = 2;
  items.push_back(dashed);
  viz::Disc d;
  d.center = {240, 40};
  d.radius = 18;
  d.fill = {0.9f, 0.3f, 0.1f, 1};
  d.outline = {0, 0, 0, 1};
  d.outline_px = 2;
  items.push_back(d);
  viz::ArrowField arrows;
  arrows.length = 40;
  arrows.arrows.push_back({{30, 150}, {0.8f, 0.6f}, {0, 0, 0, 1}});
  items.push_back(arrows);

  const image::CompareResult r = image::compareImages(renderer().draw(f), vector::rasterizeFrame(f));
  ASSERT_TRUE(r.same_size);
  // measured 38.9 dB: the edges' anti-aliasing differs, not where they lie
  EXPECT_GT(r.psnr, 35.0) << image::describe(r);
}

}  // namespace
}  // namespace ambient::render
