// drawPlot: data range, margins from the tick labels, the data panel and the chrome panel.
#include "viz/plot.h"

#include <algorithm>
#include <cmath>

#include "viz/plot_parts.h"
#include "viz/plot_text.h"
#include "viz/style.h"

namespace ambient::viz {
namespace {

using plot_detail::Axis;
using plot_detail::Mapping;
using plot_detail::Metrics;
using plot_detail::Ticks;

constexpr double kPad = 0.04;   // data padding, fraction of the range per side

// the range of one axis in axis units: the limits if given, else the data padded
Axis axisRange(const Plot& plot, bool is_x) {
  Axis a;
  a.log = is_x ? plot.axes.xlog : plot.axes.ylog;
  const auto& lim = is_x ? plot.axes.xlim : plot.axes.ylim;
  double lo = INFINITY, hi = -INFINITY;
  auto add = [&](double v) {
    const double u = a.toAxis(v);
    if (std::isfinite(u)) lo = std::min(lo, u), hi = std::max(hi, u);
  };
  if (lim) {
    add(lim->first);
    add(lim->second);
  } else {
    // series, then marks and bands on x so that they are visible
    for (const PlotSeries& s : plot.series) {
      const size_t n = std::min(s.x.size(), s.y.size());
      for (size_t i = 0; i < n; ++i)
        if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) add(is_x ? s.x[i] : s.y[i]);
    }
    if (is_x) {
      for (const PlotMark& mk : plot.marks) add(mk.x);
      for (const PlotBand& b : plot.bands) add(b.x0), add(b.x1);
    }
  }
  // nothing drawable: a unit range (a decade on log axes)
  if (!(lo <= hi)) lo = 0, hi = 1;
  if (hi == lo) {
    const double d = a.log ? 0.5 : (lo != 0 ? 0.05 * std::abs(lo) : 0.5);
    lo -= d, hi += d;
  } else if (!lim) {
    const double d = kPad * (hi - lo);
    lo -= d, hi += d;
  }
  a.lo = lo;
  a.hi = hi;
  return a;
}

// the data area left inside `rect` by the margins that the current ticks need
PixelRect innerArea(const PixelRect& rect, const PlotAxes& axes, const Mapping& map,
                    const Ticks& xt, const Ticks& yt, const Metrics& m) {
  const float left = m.outer + (axes.ylabel.empty() ? 0 : m.label_font + m.label_pad) +
                     yt.label_extent + m.tick_pad + m.tick_len;
  const float x_offset = xt.offset.empty() || !axes.xlabel.empty() ? 0 : 1.15f * m.tick_font;
  const float bottom = m.outer + (axes.xlabel.empty() ? 0 : m.label_font + m.label_pad) +
                       m.tick_font + m.tick_pad + m.tick_len + x_offset;
  float top = m.outer + (axes.title.empty() ? 0.5f * m.tick_font : m.title_font + m.title_pad);
  if (!yt.offset.empty()) top = std::max(top, m.outer + 1.45f * m.tick_font);
  // the last x label may stick out to the right of the frame
  float right = m.outer;
  if (!xt.major.empty() && map.area.w > 0) {
    const float overhang = 0.5f * richTextWidth(xt.labels.back(), m.tick_font) -
                           (map.area.x + map.area.w - map.px(xt.major.back()));
    right = std::max(right, m.outer + overhang);
  }
  // whole pixels, so the frame lines are crisp
  PixelRect a;
  a.x = std::round(rect.x + left);
  a.y = std::round(rect.y + top);
  a.w = std::max(1.0f, std::round(rect.x + rect.w - right) - a.x);
  a.h = std::max(1.0f, std::round(rect.y + rect.h - bottom) - a.y);
  return a;
}

// one data unit the same length on both axes: grow a free range, or shrink the area
void equalAspect(Mapping& map, const PlotAxes& axes) {
  const double sx = map.area.w / (map.x.hi - map.x.lo), sy = map.area.h / (map.y.hi - map.y.lo);
  if (std::abs(sx - sy) <= 1e-9 * sx) return;
  // the axis with more px per unit must show more units
  Axis& grow = sx > sy ? map.x : map.y;
  const bool fixed = sx > sy ? axes.xlim.has_value() : axes.ylim.has_value();
  const double s = std::min(sx, sy);
  if (!fixed) {
    const double len = (sx > sy ? map.area.w : map.area.h) / s, mid = 0.5 * (grow.lo + grow.hi);
    grow.lo = mid - 0.5 * len;
    grow.hi = mid + 0.5 * len;
    return;
  }
  // both fixed (or the one to grow is): a smaller area, centred
  const float w = float((map.x.hi - map.x.lo) * s), h = float((map.y.hi - map.y.lo) * s);
  map.area.x = std::round(map.area.x + 0.5f * (map.area.w - w));
  map.area.y = std::round(map.area.y + 0.5f * (map.area.h - h));
  map.area.w = std::max(1.0f, std::round(w));
  map.area.h = std::max(1.0f, std::round(h));
}

// a series as polylines and discs in axis units; samples in px for the legend placement
void addSeries(std::vector<Item>& items, std::vector<Vec2>& samples, const PlotSeries& s,
               const Mapping& map, const Metrics& m) {
  const size_t n = std::min(s.x.size(), s.y.size());
  Polyline line;
  line.color = s.color;
  line.width_px = s.width_pt * m.pt;
  line.dash_px = s.dashed ? 3.7f * line.width_px : 0;
  auto flush = [&] {
    if (s.line && line.points.size() >= 2) items.push_back(line);
    line.points.clear();
  };
  Vec2 last_px{0, 0};
  bool have_last = false;
  const float spacing = 0.5f * m.legend_font;
  for (size_t i = 0; i < n; ++i) {
    const double ax = map.x.toAxis(s.x[i]), ay = map.y.toAxis(s.y[i]);
    if (!std::isfinite(ax) || !std::isfinite(ay)) {
      flush();
      have_last = false;
      continue;
    }
    line.points.push_back({float(ax), float(ay)});
    if (s.markers) {
      Disc d;
      d.center = {float(ax), float(ay)};
      d.radius = s.marker_pt * m.pt;
      d.radius_px = true;
      d.fill = s.color;
      d.outline = s.marker_edge;
      d.outline_px = s.marker_edge_pt * m.pt;
      items.push_back(d);
    }
    // samples along the drawn path, about every half a legend line
    const Vec2 p{map.px(ax), map.py(ay)};
    const int steps = (have_last && s.line)
                          ? std::clamp(int(std::hypot(p.x - last_px.x, p.y - last_px.y) / spacing), 1, 400)
                          : 1;
    for (int k = 1; k <= steps; ++k) {
      const float f = float(k) / steps;
      if (samples.size() < 200000)
        samples.push_back(have_last ? Vec2{last_px.x + (p.x - last_px.x) * f, last_px.y + (p.y - last_px.y) * f} : p);
    }
    last_px = p;
    have_last = true;
  }
  flush();
}

// how many of `samples` (px) lie within `pad` of the box
long samplesNear(const PixelRect& box, const std::vector<Vec2>& samples, float pad) {
  long n = 0;
  for (const Vec2& q : samples)
    if (q.x >= box.x - pad && q.x <= box.x + box.w + pad && q.y >= box.y - pad && q.y <= box.y + box.h + pad) ++n;
  return n;
}

// The box a mark's label takes beside its line, clear of the data: at the top right of the
// line if that is free, else the top left, then lower down, right before left, in steps of a
// text line; when no place is free, the one nearest the fewest samples. `pad` (px) keeps it
// clear of markers around the samples.
PixelRect markLabelBox(const PlotMark& mk, const Mapping& map, const Metrics& m,
                       const std::vector<Vec2>& samples, float pad, Vec2& pos, Vec2& anchor) {
  const float w = richTextWidth(mk.label, m.tick_font), h = m.tick_font;
  const float x = map.px(map.x.toAxis(mk.x)), gap = 0.4f * m.tick_font;
  const bool right_fits = x + gap + w <= map.area.x + map.area.w;
  const bool left_fits = x - gap - w >= map.area.x;
  PixelRect best{};
  long best_n = -1;
  const float top = map.area.y + 0.3f * m.tick_font, bottom = map.area.y + map.area.h - 1.3f * m.tick_font;
  for (float y = top; y <= std::max(top, bottom); y += m.tick_font) {
    for (const bool left : {false, true}) {
      if (left ? !left_fits && right_fits : !right_fits) continue;
      const PixelRect box{left ? x - gap - w : x + gap, y, w, h};
      const long n = samplesNear(box, samples, pad);
      if (best_n < 0 || n < best_n) {
        best_n = n, best = box;
        pos = {left ? x - gap : x + gap, y};
        anchor = {left ? 1.0f : 0.0f, 0};
      }
      if (n == 0) return best;
    }
  }
  return best;
}

}  // namespace

namespace plot_detail {
Color bandColor(const PlotBand& band) { return band.color.a >= 1 ? withAlpha(band.color, 0.18f) : band.color; }
}  // namespace plot_detail

PlotArea drawPlot(Frame& frame, const PixelRect& rect, const Plot& plot, float px_per_pt) {
  const Metrics m(px_per_pt > 0 ? px_per_pt : 1);
  const Axis x0 = axisRange(plot, true), y0 = axisRange(plot, false);

  // margins depend on the tick labels and the ticks on the area: iterate to a fixed point
  Mapping map;
  Ticks xt, yt;
  for (int pass = 0; pass < 3; ++pass) {
    const PixelRect area = innerArea(rect, plot.axes, map, xt, yt, m);
    map.area = area;
    map.x = x0;
    map.y = y0;
    if (plot.axes.equal_aspect) equalAspect(map, plot.axes);
    const Ticks nx = plot_detail::chooseTicks(map.x, map.area.w, true, m);
    const Ticks ny = plot_detail::chooseTicks(map.y, map.area.h, false, m);
    const bool same = pass > 0 && nx.labels == xt.labels && ny.labels == yt.labels;
    xt = nx;
    yt = ny;
    if (same) break;
  }

  // the data panel: bands, grid, series, marks, clipped to the area
  Panel data;
  data.viewport = map.area;
  data.world = {map.x.lo, map.x.hi, map.y.lo, map.y.hi};
  for (const PlotBand& b : plot.bands) {
    const double a0 = map.x.toAxis(b.x0), a1 = map.x.toAxis(b.x1);
    if (!std::isfinite(a0) || !std::isfinite(a1)) continue;
    const float ylo = float(map.y.lo), yhi = float(map.y.hi);
    data.items.push_back(Polygon{{{float(a0), ylo}, {float(a1), ylo}, {float(a1), yhi}, {float(a0), yhi}},
                                 plot_detail::bandColor(b)});
  }
  if (plot.axes.grid) plot_detail::addTickGrid(data.items, map, xt, yt, m);
  std::vector<Vec2> samples;
  for (const PlotSeries& s : plot.series) addSeries(data.items, samples, s, map, m);
  for (const PlotMark& mk : plot.marks) {
    const double ax = map.x.toAxis(mk.x);
    if (!std::isfinite(ax) || ax < map.x.lo || ax > map.x.hi) continue;
    Polyline l;
    l.points = {{float(ax), float(map.y.lo)}, {float(ax), float(map.y.hi)}};
    l.color = mk.color;
    l.width_px = 1.2f * m.pt;
    l.dash_px = mk.dashed ? 4.0f * m.pt : 0;
    data.items.push_back(l);
  }
  const int index = static_cast<int>(frame.panels.size());
  frame.panels.push_back(std::move(data));

  // the chrome panel: world coordinates are image px (y down: ymin is the bottom edge)
  Panel chrome;
  chrome.viewport = rect;
  chrome.world = {rect.x, rect.x + rect.w, rect.y + rect.h, rect.y};
  chrome.clip = false;
  plot_detail::addAxesChrome(chrome.items, map, xt, yt, plot.axes, rect, m);
  std::vector<PixelRect> avoid;
  float marker_px = 0;  // the largest marker radius, px
  for (const PlotSeries& ps : plot.series)
    if (ps.markers) marker_px = std::max(marker_px, (ps.marker_pt + ps.marker_edge_pt) * m.pt);
  for (const PlotMark& mk : plot.marks) {
    const double ax = map.x.toAxis(mk.x);
    if (mk.label.empty() || !std::isfinite(ax) || ax < map.x.lo || ax > map.x.hi) continue;
    Vec2 pos, anchor;
    avoid.push_back(markLabelBox(mk, map, m, samples, marker_px + 1, pos, anchor));
    addRichText(chrome.items, mk.label, pos, m.tick_font, mk.color, anchor);
  }
  if (plot.axes.legend) plot_detail::addLegend(chrome.items, plot, map, samples, avoid, m);
  frame.panels.push_back(std::move(chrome));
  return {map.area, frame.panels[index].world, index};
}

}  // namespace ambient::viz
