// drawPlot as plain data: the data panel's mapping, padding, equal aspect, log axes, legend,
// label spacing and degenerate input.
#include <gtest/gtest.h>

#include <cmath>

#include "viz/plot.h"
#include "viz/plot_text.h"

namespace ambient::viz {
namespace {

constexpr PixelRect kRect{0, 0, 640, 480};

Frame blank() {
  Frame f;
  f.width = 640;
  f.height = 480;
  return f;
}

PlotSeries series(std::vector<double> x, std::vector<double> y, std::string label = "") {
  PlotSeries s;
  s.x = std::move(x);
  s.y = std::move(y);
  s.label = std::move(label);
  s.color = {0, 0, 1, 1};
  return s;
}

// px of a point in axis units through a panel's viewport and world rect
Vec2 toPx(const Panel& p, double ax, double ay) {
  const WorldRect& w = p.world;
  return {float(p.viewport.x + (ax - w.xmin) / (w.xmax - w.xmin) * p.viewport.w),
          float(p.viewport.y + p.viewport.h - (ay - w.ymin) / (w.ymax - w.ymin) * p.viewport.h)};
}

std::vector<const Text*> texts(const Frame& f) {
  std::vector<const Text*> out;
  for (const Panel& p : f.panels)
    for (const Item& it : p.items)
      if (const Text* t = std::get_if<Text>(&it)) out.push_back(t);
  return out;
}

const Text* findText(const Frame& f, const std::string& s) {
  for (const Text* t : texts(f))
    if (t->text == s) return t;
  return nullptr;
}

int countPolygons(const Panel& p) {
  int n = 0;
  for (const Item& it : p.items) n += std::holds_alternative<Polygon>(it);
  return n;
}

TEST(DrawPlot, DataPointMapsToExpectedPixel) {
  Plot p;
  p.axes.xlim = {{0.0, 10.0}};
  p.axes.ylim = {{-1.0, 1.0}};
  p.series = {series({2.5, 7.5}, {0.5, -0.5})};
  Frame f = blank();
  const PlotArea a = drawPlot(f, kRect, p, 1.0f);
  ASSERT_GE(a.panel, 0);
  const Panel& data = f.panels[a.panel];
  EXPECT_EQ(data.world.xmin, 0);
  EXPECT_EQ(data.world.xmax, 10);
  EXPECT_EQ(data.world.ymin, -1);
  EXPECT_EQ(data.world.ymax, 1);
  EXPECT_EQ(data.viewport.x, a.area.x);
  EXPECT_EQ(data.viewport.w, a.area.w);
  EXPECT_TRUE(data.clip);

  // the area leaves margins inside the rect, and (2.5, 0.5) sits a quarter in from the top left
  EXPECT_GT(a.area.x, kRect.x + 10);
  EXPECT_LT(a.area.x + a.area.w, kRect.x + kRect.w);
  EXPECT_GT(a.area.y, kRect.y);
  EXPECT_LT(a.area.y + a.area.h, kRect.y + kRect.h - 10);
  const Vec2 q = toPx(data, 2.5, 0.5);
  EXPECT_NEAR(q.x, a.area.x + 0.25f * a.area.w, 1e-3);
  EXPECT_NEAR(q.y, a.area.y + 0.25f * a.area.h, 1e-3);

  // the tick label "4" is centred on the pixel column of x = 4
  const Text* four = findText(f, "4");
  ASSERT_NE(four, nullptr);
  EXPECT_TRUE(four->pos_px);
  const float w4 = textWidth("4", four->size_px);
  EXPECT_NEAR(four->pos.x + 0.5f * w4, toPx(data, 4, 0).x, 0.5);
  EXPECT_GT(four->pos.y, a.area.y + a.area.h);
}

TEST(DrawPlot, RangeFromDataIsPadded) {
  Plot p;
  p.series = {series({0, 10}, {-2, 2})};
  Frame f = blank();
  const PlotArea a = drawPlot(f, kRect, p, 1.0f);
  EXPECT_NEAR(a.world.xmin, -0.4, 1e-9);
  EXPECT_NEAR(a.world.xmax, 10.4, 1e-9);
  EXPECT_NEAR(a.world.ymin, -2.16, 1e-9);
  EXPECT_NEAR(a.world.ymax, 2.16, 1e-9);
}

TEST(DrawPlot, EqualAspectGivesEqualPixelsPerUnit) {
  for (bool fixed : {false, true}) {
    Plot p;
    p.axes.equal_aspect = true;
    p.series = {series({0, 10}, {0, 1})};
    if (fixed) p.axes.xlim = {{0.0, 10.0}}, p.axes.ylim = {{0.0, 1.0}};
    Frame f = blank();
    const PlotArea a = drawPlot(f, kRect, p, 1.0f);
    const double sx = a.area.w / (a.world.xmax - a.world.xmin);
    const double sy = a.area.h / (a.world.ymax - a.world.ymin);
    EXPECT_NEAR(sx / sy, 1.0, 0.01) << "fixed " << fixed;
    // the data stays visible
    EXPECT_LE(a.world.xmin, 0);
    EXPECT_GE(a.world.xmax, 10);
    EXPECT_LE(a.world.ymin, 0);
    EXPECT_GE(a.world.ymax, 1);
  }
}

TEST(DrawPlot, LogAxisPutsDecadesEqualDistancesApart) {
  Plot p;
  p.axes.xlog = true;
  p.series = {series({1, 10, 100, 1000}, {1, 2, 3, 4})};
  Frame f = blank();
  const PlotArea a = drawPlot(f, kRect, p, 1.0f);
  const Panel& data = f.panels[a.panel];
  EXPECT_NEAR(a.world.xmin, -0.12, 1e-9);   // log10 units, 4 % of 3 decades
  EXPECT_NEAR(a.world.xmax, 3.12, 1e-9);
  const float d1 = toPx(data, std::log10(100.0), 0).x - toPx(data, std::log10(10.0), 0).x;
  const float d2 = toPx(data, std::log10(1000.0), 0).x - toPx(data, std::log10(100.0), 0).x;
  EXPECT_NEAR(d1, a.area.w / 3.24, 1e-2);
  EXPECT_NEAR(d1, d2, 1e-2);

  // the series is drawn in log10 units; the decade labels are there
  const Polyline* line = nullptr;
  for (const Item& it : data.items)
    if (const Polyline* l = std::get_if<Polyline>(&it); l && l->color.b == 1) line = l;
  ASSERT_NE(line, nullptr);
  ASSERT_EQ(line->points.size(), 4u);
  EXPECT_NEAR(line->points[2].x, 2.0, 1e-6);
  EXPECT_NE(findText(f, "10"), nullptr);     // "10" + raised "2" for 10², as separate runs
}

TEST(DrawPlot, LegendOnlyWithALabel) {
  Plot p;
  p.series = {series({0, 1}, {0, 1})};
  Frame f = blank();
  drawPlot(f, kRect, p, 1.0f);
  EXPECT_EQ(countPolygons(f.panels.back()), 0);

  p.series.push_back(series({0, 1}, {1, 0}, "decay"));
  Frame g = blank();
  drawPlot(g, kRect, p, 1.0f);
  EXPECT_EQ(countPolygons(g.panels.back()), 1);   // the legend box
  EXPECT_NE(findText(g, "decay"), nullptr);

  p.axes.legend = false;
  Frame h = blank();
  drawPlot(h, kRect, p, 1.0f);
  EXPECT_EQ(findText(h, "decay"), nullptr);
}

TEST(DrawPlot, LegendAvoidsTheData) {
  // data only in the right half: the legend goes to the left
  Plot p;
  std::vector<double> x, y;
  for (int i = 0; i <= 50; ++i) x.push_back(5 + 0.1 * i), y.push_back(std::sin(0.3 * i));
  p.series = {series(x, y, "signal")};
  p.axes.xlim = {{0.0, 10.0}};
  Frame f = blank();
  const PlotArea a = drawPlot(f, kRect, p, 1.0f);
  const Text* label = findText(f, "signal");
  ASSERT_NE(label, nullptr);
  EXPECT_LT(label->pos.x, a.area.x + 0.5f * a.area.w);
}

TEST(DrawPlot, TickLabelsNeverOverlap) {
  // a narrow plot with long labels: the ticks thin out
  Plot p;
  p.series = {series({123456.0, 987654.0}, {0.001, 0.002})};
  Frame f = blank();
  const PlotArea a = drawPlot(f, {0, 0, 180, 480}, p, 1.0f);
  // the row of x tick labels: the highest text below the area (the "×10⁵" factor is lower)
  float row = 1e9f;
  for (const Text* t : texts(f))
    if (t->pos.y > a.area.y + a.area.h) row = std::min(row, t->pos.y);
  std::vector<std::pair<float, float>> spans;
  for (const Text* t : texts(f))
    if (std::abs(t->pos.y - row) < 0.5f) spans.push_back({t->pos.x, t->pos.x + textWidth(t->text, t->size_px)});
  std::sort(spans.begin(), spans.end());
  ASSERT_GE(spans.size(), 2u);
  for (size_t i = 1; i < spans.size(); ++i) EXPECT_LE(spans[i - 1].second, spans[i].first);
}

TEST(DrawPlot, DegenerateDataDoesNotBreak) {
  const double nan = std::nan("");
  Plot p;
  p.axes.ylog = true;
  p.series = {series({}, {}), series({1, 1, 1}, {5, 5, 5}), series({nan, 2, nan}, {-1, nan, 3}),
              series({0, 1, 2, 3, 4}, {1, 2, nan, 4, 5})};
  Frame f = blank();
  const PlotArea a = drawPlot(f, kRect, p, 1.0f);
  EXPECT_TRUE(std::isfinite(a.world.xmin) && std::isfinite(a.world.xmax));
  EXPECT_LT(a.world.xmin, a.world.xmax);
  EXPECT_LT(a.world.ymin, a.world.ymax);
  // the NaN breaks the last series into two polylines
  int lines = 0;
  for (const Item& it : f.panels[a.panel].items)
    if (const Polyline* l = std::get_if<Polyline>(&it); l && l->color.b == 1) ++lines;
  EXPECT_EQ(lines, 3);   // the constant series, and the two halves

  Plot empty;
  Frame g = blank();
  const PlotArea b = drawPlot(g, kRect, empty, 1.0f);
  EXPECT_LT(b.world.xmin, b.world.xmax);
}

TEST(DrawPlot, TextStaysInsideTheRect) {
  Plot p;
  p.axes.title = "title";
  p.axes.xlabel = "time t (s)";
  p.axes.ylabel = "height h (m)";
  p.series = {series({-1234.5, 99999}, {-0.5, 17.25}, "a label")};
  const PixelRect rect{100, 50, 400, 300};
  Frame f = blank();
  drawPlot(f, rect, p, 1.0f);
  for (const Text* t : texts(f)) {
    const float w = textWidth(t->text, t->size_px), h = t->size_px;
    const float bw = t->vertical ? h : w, bh = t->vertical ? w : h;
    const float x0 = t->vertical ? t->pos.x : t->pos.x - t->anchor.x * w;
    const float y0 = t->vertical ? t->pos.y - bh : t->pos.y - t->anchor.y * h;
    EXPECT_GE(x0, rect.x - 0.5f) << t->text;
    EXPECT_LE(x0 + bw, rect.x + rect.w + 0.5f) << t->text;
    EXPECT_GE(y0, rect.y - 0.5f) << t->text;
    EXPECT_LE(y0 + bh, rect.y + rect.h + 0.5f) << t->text;
  }
}

}  // namespace
}  // namespace ambient::viz
