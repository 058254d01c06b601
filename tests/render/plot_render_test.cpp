// OSMesa checks of drawPlot: a thick line lands on the row the mapping says, the whole plot
// (labels included) stays inside its rectangle, and drawing is deterministic. With
// AMBIENT_PLOT_DEMO_DIR set, also writes demo figures there to look at.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "render/offscreen_renderer.h"
#include "viz/figure_layout.h"
#include "viz/plot.h"

namespace ambient {
namespace {

using viz::Plot;
using viz::PlotSeries;

constexpr int kW = 480, kH = 360;

render::OffscreenRenderer& renderer() {
  static render::OffscreenRenderer r(render::RenderOptions{kW, kH, 0});
  return r;
}

viz::Frame blank(int w = kW, int h = kH) {
  viz::Frame f;
  f.width = w;
  f.height = h;
  f.background = {1, 1, 1, 1};
  return f;
}

bool white(const image::Image& img, int x, int y) {
  const uint8_t* p = img.pixel(x, y);
  return p[0] == 255 && p[1] == 255 && p[2] == 255;
}

// a labelled plot with every kind of item
Plot fullPlot() {
  Plot p;
  p.axes.title = "Response of the platform";
  p.axes.xlabel = "frequency ω / ω_0";
  p.axes.ylabel = "amplitude (m)";
  PlotSeries a;
  PlotSeries b;
  for (int i = 0; i <= 60; ++i) {
    const double x = 0.05 * i;
    a.x.push_back(x);
    a.y.push_back(1.0 / std::sqrt(std::pow(1 - x * x, 2) + 0.04 * x * x));
    b.x.push_back(x);
    b.y.push_back(1.0 / std::sqrt(std::pow(1 - x * x, 2) + 0.36 * x * x));
  }
  a.label = "ζ = 0.1";
  a.color = {0.12f, 0.47f, 0.71f, 1};
  b.label = "ζ = 0.3";
  b.color = {0.90f, 0.42f, 0.05f, 1};
  b.dashed = true;
  p.series = {a, b};
  p.marks.push_back({1.0, "ω_nat", {0.3f, 0.3f, 0.3f, 1}, true});
  p.bands.push_back({0.8, 1.2, {0.17f, 0.63f, 0.17f, 1}, "resonance"});
  return p;
}

TEST(PlotRender, ThickHorizontalLineLandsOnTheMappedRow) {
  Plot p;
  p.axes.xlim = {{0.0, 1.0}};
  p.axes.ylim = {{0.0, 1.0}};
  p.axes.grid = false;
  PlotSeries s;
  s.x = {0.0, 1.0};
  s.y = {0.3, 0.3};
  s.color = {1, 0, 0, 1};
  s.width_pt = 6;
  p.series = {s};
  viz::Frame f = blank();
  const viz::PlotArea area = viz::drawPlot(f, {0, 0, kW, kH}, p, 1.0f);
  const image::Image img = renderer().draw(f);

  // the red rows in the middle column: centred on the mapped y, 6 px thick
  const float expected = area.area.y + area.area.h * (1 - 0.3f);
  const int x = static_cast<int>(area.area.x + 0.5f * area.area.w);
  int first = -1, last = -1;
  for (int y = 0; y < kH; ++y) {
    const uint8_t* q = img.pixel(x, y);
    if (q[0] > 200 && q[1] < 60 && q[2] < 60) {
      if (first < 0) first = y;
      last = y;
    }
  }
  ASSERT_GE(first, 0) << "no red line found";
  EXPECT_NEAR(0.5 * (first + last + 1), expected, 0.75);
  EXPECT_NEAR(last - first + 1, 6, 1);
}

TEST(PlotRender, EverythingStaysInsideTheRect) {
  // a plot in the middle of a larger frame: no ink outside its rectangle
  viz::Frame f = blank();
  const viz::PixelRect rect{60, 40, 360, 280};
  viz::drawPlot(f, rect, fullPlot(), 1.0f);
  const image::Image img = renderer().draw(f);
  int outside = 0, inside = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const bool in = x >= rect.x && x < rect.x + rect.w && y >= rect.y && y < rect.y + rect.h;
      if (!white(img, x, y)) ++(in ? inside : outside);
    }
  EXPECT_EQ(outside, 0);
  EXPECT_GT(inside, 2000);
}

TEST(PlotRender, Deterministic) {
  viz::Frame f1 = blank(), f2 = blank();
  viz::drawPlot(f1, {0, 0, kW, kH}, fullPlot(), 1.0f);
  viz::drawPlot(f2, {0, 0, kW, kH}, fullPlot(), 1.0f);
  const image::Image a = renderer().draw(f1);
  const image::Image b = renderer().draw(f2);
  EXPECT_EQ(a.rgba, b.rgba);
}

}  // namespace
}  // namespace ambient
