// OSMesa checks of drawPlot: a thick line lands on the row the mapping says, the whole plot
// (labels included) stays inside its rectangle, and drawing is deterministic. With
// AMBIENT_PLOT_DEMO_DIR set, also writes demo figures there to look at.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "image/png.h"
#include "render/renderer.h"
#include "viz/figure_layout.h"
#include "viz/plot.h"

namespace ambient {
namespace {

using viz::Plot;
using viz::PlotSeries;

constexpr int kW = 480, kH = 360;

render::Renderer& renderer() {
  static render::Renderer r(render::RenderOptions{kW, kH, 0});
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

// demo figures for a human look, only when asked for
TEST(PlotRender, DemoFigures) {
  const char* dir = std::getenv("AMBIENT_PLOT_DEMO_DIR");
  if (!dir) GTEST_SKIP() << "set AMBIENT_PLOT_DEMO_DIR to write demo figures";
  const std::string out = dir;
  const int w = 1920, h = 1440;
  const float pt = 300.0f / 72.0f;
  render::Renderer big(render::RenderOptions{w, h, 0});

  // one plot, print size
  viz::Frame f = blank(w, h);
  viz::drawPlot(f, {0, 0, float(w), float(h)}, fullPlot(), pt);
  image::writePng(big.draw(f), out + "/plot_single.png");

  // four panels: line, log-log, markers, equal-aspect path
  viz::Frame g = blank(w, h);
  viz::addFigureTitle(g, "Four panels", pt * 0.5f);
  const auto rects = viz::layoutPanels(w, h, 4, 2, viz::figureTitlePx(pt * 0.5f));
  viz::drawPlot(g, rects[0], fullPlot(), pt * 0.5f);
  Plot loglog;
  loglog.axes.title = "Spectrum";
  loglog.axes.xlabel = "f (Hz)";
  loglog.axes.ylabel = "power";
  loglog.axes.xlog = loglog.axes.ylog = true;
  PlotSeries s;
  for (int i = 0; i <= 80; ++i) {
    const double x = std::pow(10.0, -1 + 4.0 * i / 80);
    s.x.push_back(x);
    s.y.push_back(1e3 / (1 + x * x));
  }
  s.color = {0.58f, 0.40f, 0.74f, 1};
  s.label = "1/(1+f²)";
  loglog.series = {s};
  viz::drawPlot(g, rects[1], loglog, pt * 0.5f);
  Plot scatter;
  scatter.axes.xlabel = "t (s)";
  scatter.axes.ylabel = "x_1 (m)";
  PlotSeries m;
  for (int i = 0; i < 25; ++i) {
    m.x.push_back(i * 0.4);
    m.y.push_back(std::sin(i * 0.4) * 1e-3);
  }
  m.markers = true;
  m.color = {0.84f, 0.15f, 0.16f, 1};
  m.label = "samples";
  scatter.series = {m};
  viz::drawPlot(g, rects[2], scatter, pt * 0.5f);
  Plot path;
  path.axes.xlabel = "x (m)";
  path.axes.ylabel = "y (m)";
  path.axes.equal_aspect = true;
  PlotSeries c;
  for (int i = 0; i <= 200; ++i) {
    const double t = i * 0.05;
    c.x.push_back(2 * std::cos(t) + 0.3 * t);
    c.y.push_back(std::sin(t));
  }
  c.color = {0.12f, 0.47f, 0.71f, 1};
  path.series = {c};
  viz::drawPlot(g, rects[3], path, pt * 0.5f);
  image::writePng(big.draw(g), out + "/plot_grid.png");

  // screen size, one px per point, large numbers on a narrow plot beside it
  viz::Frame small = blank();
  viz::drawPlot(small, {0, 0, 320, kH}, fullPlot(), 1.0f);
  Plot wide;
  wide.axes.xlabel = "n";
  wide.series = {PlotSeries{{123456.0, 987654.0}, {0.001, 0.002}, "", {0, 0, 0, 1}}};
  viz::drawPlot(small, {320, 0, 160, kH}, wide, 1.0f);
  image::writePng(renderer().draw(small), out + "/plot_small.png");
}

}  // namespace
}  // namespace ambient
