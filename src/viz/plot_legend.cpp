// The plot legend: entries from labelled series and bands, a rounded white box in the place
// that covers the fewest data samples (matplotlib's loc="best", same candidate order).
#include <algorithm>
#include <cmath>
#include <limits>

#include "viz/plot_parts.h"
#include "viz/plot_text.h"
#include "viz/style.h"

namespace ambient::viz::plot_detail {
namespace {

struct Entry {
  std::string label;
  Color color;
  const PlotSeries* series = nullptr;   // null: a band (a filled patch)
};

// a rounded rectangle outline (px), corners of radius r
std::vector<Vec2> roundedRect(const PixelRect& b, float r) {
  std::vector<Vec2> pts;
  const float cx[] = {b.x + b.w - r, b.x + r, b.x + r, b.x + b.w - r};
  const float cy[] = {b.y + r, b.y + r, b.y + b.h - r, b.y + b.h - r};
  constexpr int kSteps = 5;
  for (int c = 0; c < 4; ++c)
    for (int k = 0; k <= kSteps; ++k) {
      // corner c sweeps from -90°·c to -90°·(c + 1): counter-clockwise on screen (y down)
      const double a = (-90.0 * c - 90.0 * k / kSteps) * M_PI / 180.0;
      pts.push_back({cx[c] + r * float(std::cos(a)), cy[c] + r * float(std::sin(a))});
    }
  return pts;
}

bool overlaps(const PixelRect& a, const PixelRect& b) {
  return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

// the least crowded of matplotlib's candidate places; ties keep the earlier one
PixelRect bestPlace(float w, float h, const Mapping& map, const std::vector<Vec2>& data_px,
                    const std::vector<PixelRect>& avoid, float pad) {
  const PixelRect& r = map.area;
  const float l = r.x + pad, rt = r.x + r.w - pad - w, cx = r.x + 0.5f * (r.w - w);
  const float t = r.y + pad, b = r.y + r.h - pad - h, cy = r.y + 0.5f * (r.h - h);
  // upper right, upper left, lower left, lower right, right, center left, center right,
  // lower center, upper center, center
  const Vec2 places[] = {{rt, t}, {l, t}, {l, b}, {rt, b}, {rt, cy}, {l, cy}, {rt, cy}, {cx, b}, {cx, t}, {cx, cy}};
  PixelRect best{places[0].x, places[0].y, w, h};
  long best_score = std::numeric_limits<long>::max();
  for (const Vec2& p : places) {
    const PixelRect box{p.x, p.y, w, h};
    long score = 0;
    for (const Vec2& q : data_px)
      if (q.x >= box.x && q.x <= box.x + w && q.y >= box.y && q.y <= box.y + h) ++score;
    for (const PixelRect& a : avoid)
      if (overlaps(a, box)) score += 1000;
    if (score < best_score) best_score = score, best = box;
    if (score == 0) break;
  }
  return best;
}

// a short line (and marker) or a patch for one entry, centred vertically on y
void addHandle(std::vector<Item>& items, const Entry& e, float x0, float len, float y, const Metrics& m) {
  if (!e.series) {
    const float hh = 0.35f * m.legend_font;
    items.push_back(Polygon{{{x0, y - hh}, {x0 + len, y - hh}, {x0 + len, y + hh}, {x0, y + hh}},
                            bandColor(PlotBand{0, 0, e.color, ""})});
    return;
  }
  const PlotSeries& s = *e.series;
  if (s.line) {
    Polyline l;
    l.points = {{x0, y}, {x0 + len, y}};
    l.color = s.color;
    l.width_px = s.width_pt * m.pt;
    l.dash_px = s.dashed ? 3.7f * l.width_px : 0;
    items.push_back(l);
  }
  if (s.markers) {
    Disc d;
    d.center = {x0 + 0.5f * len, y};
    d.radius = s.marker_pt * m.pt;
    d.radius_px = true;
    d.fill = s.color;
    d.outline = s.marker_edge;
    d.outline_px = s.marker_edge_pt * m.pt;
    items.push_back(d);
  }
}

}  // namespace

bool addLegend(std::vector<Item>& items, const Plot& plot, const Mapping& map,
               const std::vector<Vec2>& data_px, const std::vector<PixelRect>& avoid,
               const Metrics& m) {
  std::vector<Entry> entries;
  for (const PlotSeries& s : plot.series)
    if (!s.label.empty()) entries.push_back({s.label, s.color, &s});
  for (const PlotBand& b : plot.bands)
    if (!b.label.empty()) entries.push_back({b.label, b.color, nullptr});
  if (entries.empty()) return false;

  // matplotlib's legend geometry in font sizes (em = the font size in points)
  const float em = m.legend_font * (2048.0f / 2384.0f);
  const float pad = 0.4f * em, spacing = 0.5f * em, handle = 2.0f * em, text_pad = 0.8f * em;
  const float row = m.legend_font;
  float text_w = 0;
  for (const Entry& e : entries) text_w = std::max(text_w, richTextWidth(e.label, m.legend_font));
  const float n = static_cast<float>(entries.size());
  const float w = std::ceil(2 * pad + handle + text_pad + text_w);
  const float h = std::ceil(2 * pad + n * row + (n - 1) * spacing);
  const PixelRect box = bestPlace(w, h, map, data_px, avoid, 0.5f * em);

  // white box with a light rounded border, then one row per entry
  const std::vector<Vec2> outline = roundedRect(box, 0.2f * em);
  items.push_back(Polygon{outline, {1, 1, 1, 0.85f}});
  Polyline border;
  border.points = outline;
  border.closed = true;
  border.color = {0.8f, 0.8f, 0.8f, 1};
  border.width_px = 0.8f * m.pt;
  items.push_back(border);
  for (size_t i = 0; i < entries.size(); ++i) {
    const float y = box.y + pad + float(i) * (row + spacing) + 0.5f * row;
    addHandle(items, entries[i], box.x + pad, handle, y, m);
    addRichText(items, entries[i].label, {box.x + pad + handle + text_pad, y}, m.legend_font,
                palette::kInk, {0, 0.5f});
  }
  return true;
}

}  // namespace ambient::viz::plot_detail
