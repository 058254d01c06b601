// Banded read back (Renderer::drawInBands, the video path) against the whole-image read back.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "pixel_frame.h"
#include "render/renderer.h"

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
  Renderer msaa(RenderOptions{kW, kH, 4});
  EXPECT_THROW(msaa.drawInBands(asymmetricFrame(), 16, [](const uint8_t*, int, int) {}), RenderError);
  EXPECT_THROW(renderer().drawInBands(asymmetricFrame(), 0, [](const uint8_t*, int, int) {}), RenderError);
}

}  // namespace
}  // namespace ambient::render
