#pragma once
// Pieces shared by the plot builder's files (plot.cpp, plot_axes.cpp, plot_legend.cpp):
// sizes in px, the axis-unit <-> px mapping, chosen ticks. Not a public API.
#include <string>
#include <vector>

#include "viz/plot.h"

namespace ambient::viz::plot_detail {

// every size of a plot in px, from matplotlib's defaults in points
struct Metrics {
  float pt = 1;                      // px per point
  float tick_font = 0, label_font = 0, title_font = 0, legend_font = 0;   // px: font heights
  float spine = 0;                   // px: axes frame width
  float tick_len = 0, minor_len = 0, tick_w = 0, minor_w = 0;             // px
  float tick_pad = 0, label_pad = 0, title_pad = 0, outer = 0;            // px
  float grid_w = 0;                  // px
  explicit Metrics(float px_per_pt);
};

// one axis: its range in axis units (log10 of the data on a log axis)
struct Axis {
  double lo = 0, hi = 1;
  bool log = false;
  double toAxis(double data) const;  // NaN when not drawable (non-finite, <= 0 on log)
};

// the data area and its mapping axis units -> image px
struct Mapping {
  PixelRect area;                    // px
  Axis x, y;
  float px(double ax) const { return area.x + float((ax - x.lo) / (x.hi - x.lo)) * area.w; }
  float py(double ay) const { return area.y + area.h - float((ay - y.lo) / (y.hi - y.lo)) * area.h; }
};

// ticks of one axis in axis units, with their labels
struct Ticks {
  std::vector<double> major, minor;  // axis units
  std::vector<std::string> labels;   // one per major tick
  std::string offset;                // "×10⁻³": the factor the labels are scaled by ("" = none)
  float label_extent = 0;            // px: widest label (x: width; y: width)
};

// ticks for `axis` that leave room between labels along `length_px` (horizontal: widths)
Ticks chooseTicks(const Axis& axis, float length_px, bool horizontal, const Metrics& m);

// axes frame, ticks and tick labels, axis labels and title into `items` (image px world)
void addAxesChrome(std::vector<Item>& items, const Mapping& map, const Ticks& xt, const Ticks& yt,
                   const PlotAxes& axes, const PixelRect& rect, const Metrics& m);

// grid lines at the major ticks into the data panel's items (axis units)
void addTickGrid(std::vector<Item>& items, const Mapping& map, const Ticks& xt, const Ticks& yt,
                 const Metrics& m);

// legend box in the least crowded place of the data area; `data_px` are sampled points of the
// drawn data and `avoid` rectangles (mark labels) to keep clear of. Nothing when no entry.
// Returns whether a legend was added.
bool addLegend(std::vector<Item>& items, const Plot& plot, const Mapping& map,
               const std::vector<Vec2>& data_px, const std::vector<PixelRect>& avoid,
               const Metrics& m);

// the fill colour of a band (opaque colours get the default translucency)
Color bandColor(const PlotBand& band);

}  // namespace ambient::viz::plot_detail
