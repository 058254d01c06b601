#pragma once
// 2D plots (line/marker series, vertical marks, shaded bands) as plain Frame items, laid out
// like a matplotlib paper figure: outward ticks, tick labels, axis labels, title and legend.
// Sizes are given in points and turned into pixels with `px_per_pt` (dpi / 72 for print
// figures: a 6.4 × 4.8 in figure at 300 dpi is 1920 × 1440 px with px_per_pt = 300 / 72).
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "viz/frame.h"

namespace ambient::viz {

// One data series. Points with a NaN coordinate (or a non-positive one on a log axis) are
// not drawn and break the line.
struct PlotSeries {
  std::vector<double> x, y;          // data units, same length (extra points are ignored)
  std::string label;                 // legend entry ("" = not in the legend)
  Color color;
  bool line = true;                  // polyline through the points
  bool markers = false;              // a disc at each point
  float width_pt = 1.6f;             // line width, points (px = pt * px_per_pt)
  float marker_pt = 3.0f;            // marker radius, points
  Color marker_edge{1, 1, 1, 1};     // ring around each marker
  float marker_edge_pt = 0.5f;       // its width, points
  bool dashed = false;
};

// A dashed (or solid) vertical line across the data area at x, its label at the top.
struct PlotMark {
  double x;                          // data units
  std::string label;                 // "" = none; "_" / "^" markup and Unicode sub/superscripts work
  Color color;
  bool dashed = true;
};

// A shaded x-range behind the data over the full height. An opaque colour is drawn at 18 %
// alpha; give a translucent colour to choose the alpha yourself.
struct PlotBand {
  double x0, x1;                     // data units
  Color color;
  std::string label;                 // legend entry ("" = none)
};

struct PlotAxes {
  std::string title, xlabel, ylabel;              // "" = none; "_x", "_{..}", "^{..}" markup works
  bool xlog = false, ylog = false;                // base-10 log axes (ticks at decades + minor 2..9)
  std::optional<std::pair<double, double>> xlim, ylim;   // else from data with ~4 % padding
  bool equal_aspect = false;                      // paths: one data unit is the same length on x and y
  bool grid = true;                               // light grid at major ticks
  bool legend = true;                             // legend box (best corner: the one overlapping least data)
};

struct Plot {
  PlotAxes axes;
  std::vector<PlotSeries> series;
  std::vector<PlotMark> marks;
  std::vector<PlotBand> bands;
};

// the data rectangle, its mapping, its panel index
struct PlotArea {
  PixelRect area;                    // px, top-left origin
  WorldRect world;                   // axis units (log10 of the data on log axes)
  int panel = -1;                    // index into frame.panels
};

// Adds the plot to `frame` inside `rect` (px): a data panel (world = data range in axis units:
// log10 values on log axes; clipped) with bands, grid, series, marks; then a second, unclipped
// panel whose world coordinates are image pixels, with the axes frame, ticks, tick labels, axis
// labels, title and legend (text in px). Returns the data area so a caller can add its own items
// to frame.panels[panel] (e.g. a flow field under equal-aspect axes). With equal_aspect the data
// range grows on the axis that is not fixed by xlim/ylim; when both are fixed the data area
// shrinks instead (centred in the room the margins leave). Empty or degenerate data give a unit
// range; nothing throws.
PlotArea drawPlot(Frame& frame, const PixelRect& rect, const Plot& plot, float px_per_pt);

// Nice tick positions inside [lo, hi] (data units, either order). Linear: multiples of a
// 1, 2 or 5 × 10^k step, the smallest such step that gives at most `max_ticks` ticks (so 4–8 for
// the default). Log (lo, hi > 0): the decades inside the range, every 2nd/3rd/5th/10th… decade
// when there are more than `max_ticks`; a range holding fewer than three decades gets 1-2-5
// (or 1…9) × 10^k ticks instead. Returns an empty vector for a non-finite or empty log range.
std::vector<double> niceTicks(double lo, double hi, bool log, int max_ticks = 8);

// Minor ticks of a log axis: m × 10^k for m = 2…9 inside [lo, hi] (data units); none when the
// range spans more than 12 decades.
std::vector<double> minorLogTicks(double lo, double hi);

// The label of a tick at `value` on an axis whose ticks are `step` apart (data units on a
// linear axis; ignored on a log axis). Linear: as many decimals as the step needs ("0.5", "1",
// "−2.5" with a Unicode minus); "1e-3"/"2.5e5" style when |value| >= 1e5 or step < 1e-3.
// Log: a decade as 10 with a Unicode superscript exponent ("10³", "10⁻²"; drawPlot renders the
// superscript glyphs the font lacks as raised small digits), other values as plain numbers.
std::string tickLabel(double value, double step, bool log);

// Text heights used by plots, px for a given px_per_pt (DejaVu Sans, matched to matplotlib's
// point sizes: a 9 pt label is 9 pt from ascender to descender of the em, not of the line).
float plotTextPx(float pt, float px_per_pt);

}  // namespace ambient::viz
