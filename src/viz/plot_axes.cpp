// Plot axes: sizes, tick choice (labels never collide), axes frame, ticks, labels, grid.
#include <algorithm>
#include <cmath>
#include <limits>

#include "viz/plot_parts.h"
#include "viz/plot_text.h"
#include "viz/style.h"

namespace ambient::viz::plot_detail {
namespace {

// ticks at `values` (data units) as axis units with labels; very large or fine linear ticks
// share a power of ten written once beside the axis (matplotlib's offset text)
Ticks labelled(const std::vector<double>& values, const Axis& a, float font) {
  Ticks t;
  double step = values.size() >= 2 ? values[1] - values[0] : 0;
  double big = 0;
  for (double v : values) big = std::max(big, std::abs(v));
  double factor = 1;
  if (!a.log && big > 0 && (big >= 1e5 || (step > 0 && step < 1e-3))) {
    const int k = static_cast<int>(std::floor(std::log10(big) + 1e-9));
    factor = std::pow(10.0, k);
    step /= factor;
    t.offset = "\xC3\x97" + tickLabel(factor, 0, true);   // "×10ᵏ"
  }
  for (double v : values) {
    t.major.push_back(a.log ? std::log10(v) : v);
    t.labels.push_back(tickLabel(v / factor, step, a.log));
    t.label_extent = std::max(t.label_extent, richTextWidth(t.labels.back(), font));
  }
  return t;
}

// whether neighbouring labels keep a gap along an axis `length` px long
bool fits(const Ticks& t, const Axis& a, float length, bool horizontal, float font) {
  const double scale = length / (a.hi - a.lo);
  for (size_t i = 1; i < t.major.size(); ++i) {
    const double d = (t.major[i] - t.major[i - 1]) * scale;
    const double need = horizontal ? 0.5 * (richTextWidth(t.labels[i - 1], font) +
                                            richTextWidth(t.labels[i], font)) + 0.8 * font
                                   : 1.35 * font;
    if (d < need) return false;
  }
  return true;
}

// minor ticks of a log axis that are not major ticks: the skipped decades when majors are
// further apart than a decade, else 2..9 × 10^k
std::vector<double> logMinors(const Axis& a, const std::vector<double>& major) {
  std::vector<double> out;
  const bool sparse = major.size() >= 2 && major[1] - major[0] > 1.5;
  std::vector<double> cand;
  if (sparse) {
    for (double e = std::ceil(a.lo); e <= a.hi; ++e) cand.push_back(e);
  } else {
    for (double v : minorLogTicks(std::pow(10.0, a.lo), std::pow(10.0, a.hi))) cand.push_back(std::log10(v));
  }
  for (double c : cand)
    if (std::none_of(major.begin(), major.end(), [&](double m) { return std::abs(m - c) < 1e-6; }))
      out.push_back(c);
  return out;
}

Polyline segment(Vec2 a, Vec2 b, Color color, float width) {
  Polyline p;
  p.points = {a, b};
  p.color = color;
  p.width_px = width;
  return p;
}

bool inside(float v, float lo, float len) { return v >= lo - 0.5f && v <= lo + len + 0.5f; }

}  // namespace

Metrics::Metrics(float px_per_pt) : pt(px_per_pt) {
  // matplotlib's rc defaults (points), text a touch smaller as in a paper figure
  tick_font = plotTextPx(9, pt);
  label_font = plotTextPx(10, pt);
  title_font = plotTextPx(11, pt);
  legend_font = plotTextPx(9, pt);
  spine = 0.8f * pt;
  tick_len = 3.5f * pt;
  minor_len = 2.0f * pt;
  tick_w = 0.8f * pt;
  minor_w = 0.6f * pt;
  tick_pad = 3.5f * pt;
  label_pad = 4.0f * pt;
  title_pad = 6.0f * pt;
  outer = 4.0f * pt;
  grid_w = 0.8f * pt;
}

double Axis::toAxis(double data) const {
  if (!std::isfinite(data)) return std::numeric_limits<double>::quiet_NaN();
  if (!log) return data;
  return data > 0 ? std::log10(data) : std::numeric_limits<double>::quiet_NaN();
}

Ticks chooseTicks(const Axis& a, float length_px, bool horizontal, const Metrics& m) {
  const double lo = a.log ? std::pow(10.0, a.lo) : a.lo;
  const double hi = a.log ? std::pow(10.0, a.hi) : a.hi;
  // fewer and fewer ticks until the labels fit
  Ticks t;
  for (int max_ticks = 8; max_ticks >= 2; --max_ticks) {
    t = labelled(niceTicks(lo, hi, a.log, max_ticks), a, m.tick_font);
    if (fits(t, a, length_px, horizontal, m.tick_font)) break;
  }
  if (a.log) t.minor = logMinors(a, t.major);
  return t;
}

void addAxesChrome(std::vector<Item>& items, const Mapping& map, const Ticks& xt, const Ticks& yt,
                   const PlotAxes& axes, const PixelRect& rect, const Metrics& m) {
  const PixelRect& r = map.area;
  const float bottom = r.y + r.h;
  const Color ink = palette::kInk;

  // the axes frame
  Polyline frame;
  frame.points = {{r.x, r.y}, {r.x + r.w, r.y}, {r.x + r.w, bottom}, {r.x, bottom}};
  frame.closed = true;
  frame.color = ink;
  frame.width_px = m.spine;
  items.push_back(frame);

  // outward ticks; round caps, so each stops half a width short
  for (double v : xt.minor) {
    const float x = map.px(v);
    if (inside(x, r.x, r.w)) items.push_back(segment({x, bottom}, {x, bottom + m.minor_len - 0.5f * m.minor_w}, ink, m.minor_w));
  }
  for (double v : yt.minor) {
    const float y = map.py(v);
    if (inside(y, r.y, r.h)) items.push_back(segment({r.x, y}, {r.x - m.minor_len + 0.5f * m.minor_w, y}, ink, m.minor_w));
  }
  for (size_t i = 0; i < xt.major.size(); ++i) {
    const float x = map.px(xt.major[i]);
    if (!inside(x, r.x, r.w)) continue;
    items.push_back(segment({x, bottom}, {x, bottom + m.tick_len - 0.5f * m.tick_w}, ink, m.tick_w));
    addRichText(items, xt.labels[i], {x, bottom + m.tick_len + m.tick_pad}, m.tick_font, ink, {0.5f, 0});
  }
  for (size_t i = 0; i < yt.major.size(); ++i) {
    const float y = map.py(yt.major[i]);
    if (!inside(y, r.y, r.h)) continue;
    items.push_back(segment({r.x, y}, {r.x - m.tick_len + 0.5f * m.tick_w, y}, ink, m.tick_w));
    addRichText(items, yt.labels[i], {r.x - m.tick_len - m.tick_pad, y}, m.tick_font, ink, {1, 0.5f});
  }

  // shared powers of ten: above the y axis, below the right end of the x axis
  if (!yt.offset.empty())
    addRichText(items, yt.offset, {r.x, r.y - 0.35f * m.tick_font}, m.tick_font, ink, {0, 1});
  if (!xt.offset.empty())
    addRichText(items, xt.offset, {r.x + r.w, bottom + m.tick_len + m.tick_pad + 1.15f * m.tick_font},
                m.tick_font, ink, {1, 0});

  // axis labels beside the tick labels, the title above the frame
  const float cx = r.x + 0.5f * r.w, cy = r.y + 0.5f * r.h;
  if (!axes.xlabel.empty())
    addRichText(items, axes.xlabel, {cx, bottom + m.tick_len + m.tick_pad + m.tick_font + m.label_pad},
                m.label_font, ink, {0.5f, 0});
  if (!axes.ylabel.empty()) {
    const float x = r.x - m.tick_len - m.tick_pad - yt.label_extent - m.label_pad - m.label_font;
    addRichText(items, axes.ylabel, {std::max(x, rect.x), cy}, m.label_font, ink, {0.5f, 0}, true);
  }
  if (!axes.title.empty()) {
    // centred over the frame, but inside the plot's rectangle: a title wider than it is set
    // smaller, one near an edge slides inwards
    const float room = 0.98f * rect.w, wide = richTextWidth(axes.title, m.title_font);
    const float font = wide > room ? m.title_font * room / wide : m.title_font;
    const float half = 0.5f * std::min(wide, room);
    const float x = std::clamp(cx, rect.x + half, rect.x + rect.w - half);
    addRichText(items, axes.title, {x, r.y - m.title_pad}, font, ink, {0.5f, 1});
  }
}

void addTickGrid(std::vector<Item>& items, const Mapping& map, const Ticks& xt, const Ticks& yt,
                 const Metrics& m) {
  const Color c = palette::kGrid;
  const Axis& x = map.x;
  const Axis& y = map.y;
  for (double v : xt.major)
    if (v >= x.lo && v <= x.hi) items.push_back(segment({float(v), float(y.lo)}, {float(v), float(y.hi)}, c, m.grid_w));
  for (double v : yt.major)
    if (v >= y.lo && v <= y.hi) items.push_back(segment({float(x.lo), float(v)}, {float(x.hi), float(v)}, c, m.grid_w));
}

}  // namespace ambient::viz::plot_detail
