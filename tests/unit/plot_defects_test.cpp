// Layout defects that a reader sees: a title wider than its plot, a vertical mark's label on
// the data it marks, start/end markers that look like an agent.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "viz/plot.h"
#include "viz/plot_text.h"
#include "viz/style.h"

namespace ambient::viz {
namespace {

// the box (px) a single-run Text item covers
PixelRect textBox(const Text& t) {
  const float w = textWidth(t.text, t.size_px);
  return {t.pos.x - t.anchor.x * w, t.pos.y - t.anchor.y * t.size_px, w, t.size_px};
}

const Text* findText(const Frame& f, const std::string& text) {
  for (const Panel& p : f.panels)
    for (const Item& i : p.items)
      if (const auto* t = std::get_if<Text>(&i); t && t->text == text) return t;
  return nullptr;
}

TEST(PlotTitle, AWideTitleStaysInsideItsRectangle) {
  // the --sweep video's curve at 640x360: a 320 px wide half and the fig3_5 title
  Frame f;
  f.width = 640;
  f.height = 360;
  Plot plot;
  plot.axes.title = "Frequency response, m = B = C = a = k = A = 1 (T = 400)";
  plot.series.push_back({{0, 1, 2}, {0, 2, 1}, "", palette::kInk});
  const PixelRect rect{320, 44, 320, 272};
  drawPlot(f, rect, plot, 0.8f);
  const Text* t = findText(f, plot.axes.title);
  ASSERT_NE(t, nullptr);
  const PixelRect b = textBox(*t);
  EXPECT_GE(b.x, rect.x) << "title starts left of its plot";
  EXPECT_LE(b.x + b.w, rect.x + rect.w) << "title ends right of its plot (cut off by the frame)";
  EXPECT_GE(b.y, rect.y);
}

TEST(PlotMark, TheLabelAvoidsTheDataPoints) {
  // a peak right beside the mark, up to the top of the data area (fig3_5's ω_nat)
  Frame f;
  f.width = 640;
  f.height = 400;
  Plot plot;
  PlotSeries s;
  for (int i = 0; i <= 40; ++i) {
    const double x = 0.5 + 0.025 * i;
    s.x.push_back(x);
    s.y.push_back(x < 1 ? 0.1 : 15 - 20 * (x - 1));
  }
  s.markers = true;
  s.color = palette::kInk;
  plot.series.push_back(s);
  plot.marks.push_back({1.0, "mark", palette::kMuted});
  const PlotArea area = drawPlot(f, {0, 0, 640, 400}, plot, 1.0f);
  const Text* t = findText(f, "mark");
  ASSERT_NE(t, nullptr);
  const PixelRect b = textBox(*t);
  const WorldRect& w = area.world;
  for (size_t i = 0; i < s.x.size(); ++i) {
    const float px = area.area.x + float((s.x[i] - w.xmin) / (w.xmax - w.xmin)) * area.area.w;
    const float py = area.area.y + area.area.h - float((s.y[i] - w.ymin) / (w.ymax - w.ymin)) * area.area.h;
    const bool inside = px >= b.x - 3 && px <= b.x + b.w + 3 && py >= b.y - 3 && py <= b.y + b.h + 3;
    EXPECT_FALSE(inside) << "point " << i << " at (" << px << ", " << py << ") under the label";
  }
}

// distance of two colours in RGB, 0 … √3
float distance(const Color& a, const Color& b) {
  return std::sqrt((a.r - b.r) * (a.r - b.r) + (a.g - b.g) * (a.g - b.g) + (a.b - b.b) * (a.b - b.b));
}

TEST(PathMarkers, StartAndEndAreNoAgentsColour) {
  // every built-in agent colour, and the CSS green and red a scene may give a beanie
  scene::ViewSpec v;
  v.palette = {{0, 0.5f, 0, 1}, {1, 0, 0, 1}};
  for (int i = 0; i < 10; ++i) {
    const Color c = agentColor(v, i);
    EXPECT_GT(distance(c, palette::kStart), 0.3f) << "agent " << i << " looks like the start marker";
    EXPECT_GT(distance(c, palette::kEnd), 0.3f) << "agent " << i << " looks like the end marker";
  }
}

TEST(Overlay, FontScalesWithTheFrame) {
  // the box is laid out from its font: the same fraction of a 360 p and a 1080 p frame
  const float small = overlayFontPx(360, scaleFor(360, 1).px_per_pt) / 360;
  const float large = overlayFontPx(1080, scaleFor(1080, 1).px_per_pt) / 1080;
  EXPECT_NEAR(overlayFontPx(720, scaleFor(720, 2).px_per_pt), 2 * overlayFontPx(720, scaleFor(720, 1).px_per_pt), 1e-4)
      << "the scene's scale scales the box";
  EXPECT_LT(small / large, 1.25f) << "the overlay at 640x360 is too large a part of the frame";
  EXPECT_GT(small / large, 0.8f);
}

}  // namespace
}  // namespace ambient::viz
