// Banded read back (OffscreenRenderer::drawInBands, the video path) against the whole-image read back.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <utility>
#include <vector>

#include "pixel_frame.h"
#include "render/offscreen_target.h"
#include "render/offscreen_renderer.h"

namespace ambient::render {
namespace {

using namespace pixel_test;

// a picture that is different upside down and left to right: a red square near the top left,
// a translucent blue stroke across the lower half
viz::Frame asymmetricFrame() {
  viz::Frame f = pixelFrame();
  f.panels[0].items.push_back(viz::Polygon{{{4, 30}, {20, 30}, {20, 44}, {4, 44}}, kRed});
  viz::Polyline l;
  l.points = {{6, 6}, {58, 18}, {40, 24}};
  l.color = {0, 0, 1, 0.6f};
  l.width_px = 3;
  f.panels[0].items.push_back(l);
  return f;
}

struct Band {
  int y0, rows;
};

TEST(Readback, BandsReassembleToTheWholeImageTopDown) {
  const viz::Frame f = asymmetricFrame();
  const image::Image whole = renderer().draw(f);
  ASSERT_TRUE(whole.pixel(10, 48 - 37)[0] == 255 && whole.pixel(10, 48 - 37)[1] == 0);  // red, top left

  for (const int band_rows : {10, 16, 48, 64}) {
    image::Image assembled(kW, kH);
    std::vector<Band> bands;
    renderer().drawInBands(f, band_rows, [&](const uint8_t* rgba, int y0, int rows) {
      bands.push_back({y0, rows});
      std::memcpy(assembled.pixel(0, y0), rgba, static_cast<size_t>(rows) * kW * 4);
    });
    EXPECT_EQ(assembled.rgba, whole.rgba) << "bands of " << band_rows << " rows";
    // consecutive bands from the top, all full but the last, which ends at the bottom row
    ASSERT_FALSE(bands.empty());
    int next = 0;
    for (size_t i = 0; i < bands.size(); ++i) {
      EXPECT_EQ(bands[i].y0, next) << band_rows;
      if (i + 1 < bands.size()) {
        EXPECT_EQ(bands[i].rows, band_rows);
      }
      next += bands[i].rows;
    }
    EXPECT_EQ(next, kH) << band_rows;
  }
}

TEST(Readback, MultisampledRendererRefusesBands) {
  OffscreenRenderer msaa(RenderOptions{kW, kH, 4});
  EXPECT_THROW(msaa.drawInBands(asymmetricFrame(), 16, [](const uint8_t*, int, int) {}), RenderError);
  EXPECT_THROW(renderer().drawInBands(asymmetricFrame(), 0, [](const uint8_t*, int, int) {}), RenderError);
}

TEST(Background, FillsEveryPixelWithTheClearColourAtAnySize) {
  // the background is uploaded in 16-row bands (TextureRows::upload): sizes that are not a
  // multiple of the band, and a second colour after the first, must still cover every pixel
  for (const auto& [w, h] : {std::pair{70, 37}, std::pair{64, 48}, std::pair{3, 1}}) {
    OffscreenRenderer r(RenderOptions{w, h, 0});
    viz::Frame f;
    f.width = w;
    f.height = h;
    for (const viz::Color bg : {viz::Color{0.93f, 0.92f, 0.88f, 1}, viz::Color{0.1f, 0.5f, 0.9f, 0.5f}}) {
      f.background = bg;
      const image::Image img = r.draw(f);
      // premultiplied and rounded, as glClear stores it
      const uint8_t want[4] = {static_cast<uint8_t>(std::lround(bg.r * bg.a * 255)),
                               static_cast<uint8_t>(std::lround(bg.g * bg.a * 255)),
                               static_cast<uint8_t>(std::lround(bg.b * bg.a * 255)),
                               static_cast<uint8_t>(std::lround(bg.a * 255))};
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
          ASSERT_EQ(std::memcmp(img.pixel(x, y), want, 4), 0) << w << "x" << h << " at " << x << "," << y;
    }
  }
}

TEST(Background, MatchesTheMultisampledRenderersClear) {
  // the multisampled renderer still clears with glClear: both give the same background
  viz::Frame f = pixelFrame();
  f.background = {0.2f, 0.4f, 0.6f, 1};
  OffscreenRenderer msaa(RenderOptions{kW, kH, 4});
  EXPECT_EQ(renderer().draw(f).rgba, msaa.draw(f).rgba);
}

TEST(Background, RowUploadsOutsideTheFramebufferAreRefused) {
  OffscreenTarget ctx({8, 6, 0});
  ctx.bind();
  const std::vector<uint32_t> rows(8 * 6, 0xff00ff00u);
  EXPECT_NO_THROW(ctx.uploadRows(0, 0, 8, 6, rows.data(), false));
  EXPECT_NO_THROW(ctx.uploadRows(0, 2, 8, 4, rows.data(), true));
  EXPECT_THROW(ctx.uploadRows(0, 4, 8, 3, rows.data(), false), RenderError);
  EXPECT_THROW(ctx.uploadRows(0, -1, 8, 2, rows.data(), true), RenderError);
  // columns too: a sub-rectangle inside, and one that leaves the right edge
  EXPECT_NO_THROW(ctx.uploadRows(3, 1, 5, 2, rows.data(), false));
  EXPECT_THROW(ctx.uploadRows(4, 1, 5, 2, rows.data(), true), RenderError);
  // and the multisampled framebuffer has no texture to upload into
  OffscreenTarget msaa({8, 6, 4});
  msaa.bind();
  EXPECT_THROW(msaa.uploadRows(0, 0, 8, 1, rows.data(), true), RenderError);
}

}  // namespace
}  // namespace ambient::render
