// What the view draws into the picture over the scene: the Diagnostics panel's live plot and
// the Sweep panel's response curve (ambient's plot code, as `ambient render` draws figures,
// see panel_plot.h), and the spring of a drag in perturb mode.
#include "viewer/picture_overlays.h"

#include <algorithm>
#include <cmath>

#include "study/sweep_animation.h"
#include "viewer/panel_plot.h"

namespace ambient::viewer {
namespace {

// light colours for the curves on the dark panel, one per series
constexpr viz::Color kCurveColors[] = {{0.35f, 0.75f, 1.0f, 1}, {1.0f, 0.7f, 0.3f, 1}, {0.6f, 0.9f, 0.5f, 1}};
constexpr viz::Color kCurrent{1.0f, 0.3f, 0.25f, 1};

}  // namespace


void addDiagnosticsPlot(viz::Frame& frame, const SessionCore& core, const ViewState& view, ImVec4 bg) {
  if (!view.plot_window || !view.plot_rect) return;
  // the column against t up to the sample on screen
  const int column = core.plotColumn();
  viz::PlotSeries series;
  series.color = {0.35f, 0.75f, 1.0f, 1};
  series.width_pt = 1.2f;
  core.history().read([&](const HistoryData& h) {
    if (h.status.generation != core.generation()) return;
    const long last = std::min<long>(core.shownSample() - h.status.dropped, static_cast<long>(h.rows.size()) - 1);
    for (long k = 0; k <= last; ++k) {
      series.x.push_back(h.rows[k][0]);
      series.y.push_back(h.rows[k][column]);
    }
  });
  viz::Plot plot;
  plot.axes.xlabel = "t";
  plot.axes.ylabel = core.columns()[column];
  plot.axes.xlim = std::make_pair(0.0, core.playback().timeline().t_end);
  plot.axes.legend = false;
  plot.series.push_back(std::move(series));
  plot.marks.push_back({core.playback().time(), "", kPanelInk, false});
  drawPanelPlot(frame, *view.plot_window, *view.plot_rect, plot, {bg.x, bg.y, bg.z, 1}, 1.1f * view.ui_scale);
}

void addSweepPlot(viz::Frame& frame, SessionCore& core, ViewState& view, ImVec4 bg) {
  view.sweep_points_px.clear();
  if (!core.sweep() || !view.sweep_window || !view.sweep_rect) return;
  const scene::SceneSpec& spec = core.spec();
  const std::vector<std::vector<double>> results = core.sweep()->results();
  if (results.empty()) return;  // nothing to plot yet (or a system without sweep metrics)
  const scene::PanelSpec panel = study::sweepCurvePanel(spec);
  viz::Plot plot = study::sweepCurvePlot(spec, panel, results);
  plot.axes.title.clear();  // the panel's own title says it
  // x fixed over the whole sweep from the first point, 4 % padding, so the curve grows into it
  const std::vector<double>& values = spec.sweep.values;
  double lo = INFINITY, hi = -INFINITY;
  for (double v : values) {
    const double x = study::sweepCurveX(spec, panel, v);
    lo = std::min(lo, x), hi = std::max(hi, x);
  }
  if (!plot.axes.xlim && !plot.axes.xlog && hi > lo) plot.axes.xlim = std::make_pair(lo - 0.04 * (hi - lo), hi + 0.04 * (hi - lo));
  for (size_t c = 0; c < plot.series.size(); ++c) plot.series[c].color = kCurveColors[c % 3];
  // the current value: a solid mark, and a large red marker on a point at exactly that value
  if (const auto now = core.sweptValue()) {
    plot.marks.push_back({study::sweepCurveX(spec, panel, *now), "", kCurrent, false});
    const size_t n = plot.series.size();
    for (size_t c = 0; c < n; ++c)
      for (size_t i = 0; i < results.size(); ++i)
        if (std::abs(values[i] - *now) <= 1e-12 * std::max(1.0, std::abs(*now))) {
          viz::PlotSeries dot;
          dot.x = {plot.series[c].x[i]};
          dot.y = {plot.series[c].y[i]};
          dot.color = kCurrent;
          dot.line = false;
          dot.markers = true;
          dot.marker_pt = 2.2f * plot.series[c].marker_pt;
          plot.series.push_back(dot);
        }
  }
  const viz::PlotArea a = drawPanelPlot(frame, *view.sweep_window, *view.sweep_rect, plot, {bg.x, bg.y, bg.z, 1}, 1.1f * view.ui_scale);

  // where each value's point went, for clicks (the first series; axis units are log10 on log axes)
  const viz::PlotSeries& s = plot.series.front();
  const auto axis = [](double v, bool log) { return log ? std::log10(v) : v; };
  for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
    const double u = (axis(s.x[i], plot.axes.xlog) - a.world.xmin) / (a.world.xmax - a.world.xmin);
    const double w = (axis(s.y[i], plot.axes.ylog) - a.world.ymin) / (a.world.ymax - a.world.ymin);
    view.sweep_points_px.push_back({static_cast<float>(a.area.x + u * a.area.w), static_cast<float>(a.area.y + (1 - w) * a.area.h)});
  }
}


void addPerturbation(viz::Frame& frame, const SessionCore& core) {
  // the spring of a drag, from the body to the pointer
  const std::optional<PerturbDrag>& drag = core.drag();
  if (!drag || frame.panels.empty()) return;
  viz::Polyline spring;
  spring.points = {{float(drag->body_x), float(drag->body_y)}, {float(drag->x), float(drag->y)}};
  spring.color = {0.8f, 0.1f, 0.1f, 0.9f};
  spring.width_px = 2.5f;
  spring.dash_px = 8;
  frame.panels.front().items.emplace_back(std::move(spring));
  viz::Disc grip;
  grip.center = {float(drag->x), float(drag->y)};
  grip.radius = 5;
  grip.radius_px = true;
  grip.fill = {0.8f, 0.1f, 0.1f, 0.9f};
  frame.panels.front().items.emplace_back(grip);
}

}  // namespace ambient::viewer
