// The CPU path for opaque axis-aligned strokes (AxisLineRaster) against the GL capsules it
// replaces, the runs of background rows it hands to the upload, and which strokes FrameBatch
// hands to it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "render/axis_lines.h"
#include "render/frame_batch.h"
#include "render/offscreen_renderer.h"

namespace ambient::render {
namespace {

constexpr int kW = 160, kH = 120;
const viz::Color kPlate{0.93f, 0.92f, 0.87f, 1};

// a frame whose one panel covers it with an opaque plate, world units = pixels
viz::Frame plateFrame() {
  viz::Frame f;
  f.width = kW;
  f.height = kH;
  viz::Panel p;
  p.viewport = {0, 0, kW, kH};
  p.world = {0, kW, 0, kH};
  p.background = kPlate;
  f.panels.push_back(p);
  return f;
}

viz::Polyline segment(viz::Vec2 a, viz::Vec2 b, float width, viz::Color c) {
  viz::Polyline l;
  l.points = {a, b};
  l.width_px = width;
  l.color = c;
  return l;
}

// a grid like a platform's: minor and major lines at fractional positions, crossing, some
// ending inside the frame (round caps), then a closed border
viz::Frame gridFrame() {
  viz::Frame f = plateFrame();
  auto& items = f.panels[0].items;
  const viz::Color minor{0.80f, 0.79f, 0.75f, 1}, major{0.62f, 0.61f, 0.58f, 1};
  for (int i = 0; i < 9; ++i) {
    const float x = 7.3f + 17.1f * i;
    items.push_back(segment({x, -5}, {x, kH + 5.0f}, 1.5f, minor));
  }
  for (int i = 0; i < 7; ++i) {
    const float y = 5.6f + 16.7f * i;
    items.push_back(segment({i % 2 ? 12.2f : -4.0f, y}, {i % 3 ? 140.7f : 170.0f, y}, 1.5f, minor));
  }
  items.push_back(segment({41.5f, 10}, {41.5f, 100.25f}, 2.4f, major));
  items.push_back(segment({0, 60.45f}, {kW, 60.45f}, 2.4f, major));
  items.push_back(segment({80.8f, 70.2f}, {80.8f, 70.2f}, 3.0f, major));  // a dot
  viz::Polyline border;
  border.points = {{20.25f, 15.5f}, {139.5f, 15.5f}, {139.5f, 104.75f}, {20.25f, 104.75f}};
  border.closed = true;
  border.width_px = 3;
  border.color = {0.3f, 0.3f, 0.3f, 1};
  items.push_back(border);
  return f;
}

image::Image render(const viz::Frame& f, bool cpu) {
  RenderOptions o{kW, kH, 0};
  o.cpu_axis_lines = cpu;
  OffscreenRenderer r(o);
  return r.draw(f);
}

// the largest difference of any channel, and how many channels differ at all
std::pair<int, int> difference(const image::Image& a, const image::Image& b) {
  int worst = 0, count = 0;
  for (size_t i = 0; i < a.rgba.size(); ++i) {
    const int d = std::abs(int(a.rgba[i]) - int(b.rgba[i]));
    worst = std::max(worst, d);
    count += d > 0;
  }
  return {worst, count};
}

// the background as a whole image, bottom row first, rebuilt from the raster's runs
std::vector<uint32_t> fromRuns(const AxisLineRaster& r, int w, int h) {
  std::vector<uint32_t> img(static_cast<size_t>(w) * h, 0xdeadbeef);
  int next = 0;
  for (const RowRun& run : r.runs()) {
    EXPECT_EQ(run.y, next) << "runs are bottom to top and leave no gap";
    EXPECT_GT(run.rows, 0);
    for (int k = 0; k < run.rows; ++k) {
      const uint32_t* src = run.pixels + (run.repeated ? 0 : static_cast<size_t>(k) * w);
      std::copy(src, src + w, img.begin() + static_cast<ptrdiff_t>(run.y + k) * w);
    }
    next = run.y + run.rows;
  }
  EXPECT_EQ(next, h) << "runs cover every row";
  return img;
}

AxisLine vertical(float x, float y0, float y1) {
  return {{x, y0}, {x, y1}, 0.75f, {0.5f, 0.5f, 0.5f, 1}, {0, 0, -1, -1}};
}
AxisLine horizontal(float y, float x0, float x1) {
  return {{x0, y}, {x1, y}, 0.75f, {0.3f, 0.3f, 0.3f, 1}, {0, 0, -1, -1}};
}

TEST(AxisLines, PlainBackgroundIsOneRepeatedRow) {
  AxisLineRaster r;
  r.draw({}, kPlate, kW, kH);
  ASSERT_EQ(r.runs().size(), 1u);
  EXPECT_TRUE(r.runs()[0].repeated);
  EXPECT_EQ(r.runs()[0].rows, kH);
  const uint32_t clear = packClear(kPlate);
  const uint32_t* row = r.runs()[0].pixels;
  EXPECT_TRUE(std::all_of(row, row + kW, [&](uint32_t p) { return p == clear; }));
}

TEST(AxisLines, RowsOnlyVerticalSegmentsCrossRepeat) {
  // full-height vertical lines and two horizontal ones: the rows between are one row repeated
  // (shared by all three stretches); only the rows the horizontal lines touch are composed
  AxisLineRaster r;
  std::vector<AxisLine> lines;
  for (int i = 0; i < 8; ++i) lines.push_back(vertical(9.3f + 19.0f * i, -10, kH + 10.0f));
  lines.push_back(horizontal(40.5f, -10, kW + 10.0f));
  lines.push_back(horizontal(80.25f, -10, kW + 10.0f));
  r.draw(lines, kPlate, kW, kH);
  int composed = 0;
  std::vector<const uint32_t*> repeated;
  for (const RowRun& run : r.runs()) {
    if (run.repeated) repeated.push_back(run.pixels);
    else composed += run.rows;
  }
  EXPECT_EQ(repeated.size(), 3u);
  for (const uint32_t* p : repeated) EXPECT_EQ(p, repeated[0]);
  // 1.5 px wide: rows whose centre is within 1.25 px of y = 40.5 (39..41) and of 80.25 (79..81)
  EXPECT_EQ(composed, 6);
  fromRuns(r, kW, kH);
}

TEST(AxisLines, MatchTheGlCapsulesToOneLevel) {
  // (the grid has round caps inside the frame and crossings, so rows repeated where they
  // should have been composed would show here)
  const viz::Frame f = gridFrame();
  const image::Image cpu = render(f, true), gl = render(f, false);
  const auto [worst, count] = difference(cpu, gl);
  // float interpolation in llvmpipe can tip a rounding: at most one level, on a few pixels
  EXPECT_LE(worst, 1);
  EXPECT_LT(count, static_cast<int>(cpu.rgba.size() / 200));
  // and the lines are there: a minor line's centre column is darker than the plate
  EXPECT_LT(cpu.pixel(7, 30)[1], 230);
}

TEST(AxisLines, LinesAfterOtherGeometryStayInOrder) {
  // a filled square, then a line over it: the line is not leading, so GL draws it on top
  viz::Frame f = plateFrame();
  auto& items = f.panels[0].items;
  items.push_back(viz::Polygon{{{40, 40}, {120, 40}, {120, 80}, {40, 80}}, {0.1f, 0.4f, 0.8f, 1}});
  items.push_back(segment({20, 60.5f}, {140, 60.5f}, 3, {1, 0, 0, 1}));
  const image::Image cpu = render(f, true);
  EXPECT_EQ(difference(cpu, render(f, false)).first, 0);
  const uint8_t* over_square = cpu.pixel(80, kH - 61);
  EXPECT_EQ(over_square[0], 255);
  EXPECT_EQ(over_square[2], 0);
}

TEST(AxisLines, BatchTakesOnlyLeadingOpaqueAxisStrokes) {
  viz::Frame f = plateFrame();
  auto& items = f.panels[0].items;
  items.push_back(segment({0, 10.5f}, {kW, 10.5f}, 1, {0, 0, 0, 1}));        // taken
  viz::Polyline stair;                                                      // taken: 2 segments
  stair.points = {{10, 20}, {50, 20}, {50, 60}};
  items.push_back(stair);
  items.push_back(segment({0, 30}, {kW, 30}, 1, {0, 0, 0, 0.5f}));         // translucent: GL
  items.push_back(segment({0, 40}, {kW, 40}, 1, {0, 0, 0, 1}));            // after GL: GL
  FrameBatch batch;
  batch.build(f);
  EXPECT_EQ(batch.axis_lines.size(), 3u);
  EXPECT_EQ(batch.capsules.size() / kCapsuleFloats, 2u);

  // diagonal, dashed or without a covering panel: all capsules
  for (int variant = 0; variant < 3; ++variant) {
    viz::Frame g = plateFrame();
    viz::Polyline l = segment({0, 10}, {kW, variant == 0 ? 11.0f : 10.0f}, 1, {0, 0, 0, 1});
    if (variant == 1) l.dash_px = 4;
    if (variant == 2) g.panels[0].background.a = 0.5f;
    g.panels[0].items.push_back(l);
    batch.build(g);
    EXPECT_TRUE(batch.axis_lines.empty()) << variant;
  }
  // colours that are not one per point are ignored, as the GL path ignores them: the line's
  // own colour decides (here translucent, so GL draws it)
  {
    viz::Frame g = plateFrame();
    viz::Polyline l = segment({0, 10}, {kW, 10}, 1, {0, 0, 0, 0.5f});
    l.colors = {{0, 0, 0, 1}};
    g.panels[0].items.push_back(l);
    batch.build(g);
    EXPECT_TRUE(batch.axis_lines.empty());
  }
  // and none when switched off (the multisampled renderer does this)
  batch.cpu_axis_lines = false;
  batch.build(f);
  EXPECT_TRUE(batch.axis_lines.empty());
}

TEST(AxisLines, BoxIsWhereCoverageCanBeAndClipped) {
  AxisLine l{{10, 20.5f}, {30, 20.5f}, 1.0f, {0, 0, 0, 1}, {0, 0, -1, -1}};
  // centres within half width + 0.5 = 1.5 px of the segment, the edge included: rows 19..21
  // (centres 19.5..21.5), columns 8..31 (8.5 and 31.5 lie exactly 1.5 px past the ends)
  PixelBox b = axisLineBox(l, 100, 100);
  EXPECT_EQ(b.x, 8);
  EXPECT_EQ(b.w, 24);
  EXPECT_EQ(b.y, 19);
  EXPECT_EQ(b.h, 3);
  // a scissor box and the frame both clip
  l.scissor[0] = 15, l.scissor[1] = 0, l.scissor[2] = 10, l.scissor[3] = 100;
  b = axisLineBox(l, 100, 100);
  EXPECT_EQ(b.x, 15);
  EXPECT_EQ(b.w, 10);
  l.a = {-50, 20.5f}, l.b = {-10, 20.5f};
  l.scissor[2] = -1;
  EXPECT_EQ(axisLineBox(l, 100, 100).w, 0);
  // ends far beyond any frame (a zoomed-in grid) are held, not overflowed
  l.a = {-1e30f, 20.5f}, l.b = {1e30f, 20.5f};
  b = axisLineBox(l, 100, 100);
  EXPECT_EQ(b.x, 0);
  EXPECT_EQ(b.w, 100);
}

TEST(AxisLines, HugeAndNonFiniteCoordinatesAreSafe) {
  // a line across the frame from far away is drawn like the GL capsule; a NaN one is left
  // to the GL path (which draws nothing for it)
  viz::Frame f = plateFrame();
  f.panels[0].items.push_back(segment({-1e9f, 50.5f}, {1e9f, 50.5f}, 2, {0, 0, 0, 1}));
  f.panels[0].items.push_back(segment({NAN, 70.5f}, {40, 70.5f}, 2, {0, 0, 0, 1}));
  FrameBatch batch;
  batch.build(f);
  EXPECT_EQ(batch.axis_lines.size(), 1u);
  const image::Image cpu = render(f, true);
  EXPECT_LT(cpu.pixel(80, kH - 51)[0], 40);  // the far-reaching line is there
  EXPECT_LE(difference(cpu, render(f, false)).first, 1);
}

}  // namespace
}  // namespace ambient::render
