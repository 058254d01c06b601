// The session's sweep: which overrides the response curve depends on, the curve drawn into the
// picture under the Sweep panel (ambient's plot code, as `ambient render` draws sweep figures),
// and a click on a point loading that value's run.
#include <imgui.h>

#include <cmath>

#include "study/sweep_animation.h"
#include "viewer/panel_plot.h"
#include "viewer/parameters.h"
#include "viewer/session.h"
#include "viewer/ui_context.h"

namespace ambient::viewer {
namespace {

// light colours for the curves on the dark panel, one per series
constexpr viz::Color kCurveColors[] = {{0.35f, 0.75f, 1.0f, 1}, {1.0f, 0.7f, 0.3f, 1}, {0.6f, 0.9f, 0.5f, 1}};
constexpr viz::Color kCurrent{1.0f, 0.3f, 0.25f, 1};

}  // namespace

void Session::updateSweep() {
  // the curve depends on every override of the simulation and of [sweep], but not on the swept
  // parameter itself (each point sets it) nor on the view
  if (!spec_.sweep.present) {
    sweep_.reset();
    return;
  }
  std::vector<std::string> sets;
  for (const std::string& o : edits_.overrides()) {
    const std::string key = o.substr(0, o.find('='));
    if (key != spec_.sweep.parameter && (Edits::affectsSimulation(key) || key.rfind("sweep.", 0) == 0))
      sets.push_back(o);
  }
  if (!sweep_) sweep_ = std::make_unique<SweepCurve>();
  sweep_->start(doc_, sets, spec_.sweep);
}

void Session::restartSweep() {
  if (!sweep_) return;
  sweep_->cancel();
  updateSweep();
}

std::optional<double> Session::sweptValue() const {
  for (const Parameter& p : sceneParameters(spec_))
    if (p.key == spec_.sweep.parameter) return p.value;
  return std::nullopt;
}

std::optional<std::string> Session::loadSweepValue(size_t i) {
  if (!spec_.sweep.present || i >= spec_.sweep.values.size()) return std::string("no such sweep value");
  return edit(spec_.sweep.parameter, formatNumber(spec_.sweep.values[i]));
}

void Session::setSweepPlotRect(const std::array<float, 4>& window, const std::array<float, 4>& plot) {
  sweep_window_ = window;
  sweep_rect_ = plot;
}

std::optional<size_t> Session::sweepValueAt(float x, float y, float radius_px) const {
  std::optional<size_t> best;
  float best_d2 = radius_px * radius_px;
  for (size_t i = 0; i < sweep_points_px_.size(); ++i) {
    const float dx = sweep_points_px_[i][0] - x, dy = sweep_points_px_[i][1] - y;
    if (dx * dx + dy * dy <= best_d2) best_d2 = dx * dx + dy * dy, best = i;
  }
  return best;
}

void Session::addSweepPlot(viz::Frame& frame) {
  sweep_points_px_.clear();
  if (!sweep_ || !sweep_window_ || !sweep_rect_) return;
  const std::vector<std::vector<double>> results = sweep_->results();
  if (results.empty()) return;  // nothing to plot yet (or a system without sweep metrics)
  const scene::PanelSpec panel = study::sweepCurvePanel(spec_);
  viz::Plot plot = study::sweepCurvePlot(spec_, panel, results);
  plot.axes.title.clear();  // the panel's own title says it
  // x fixed over the whole sweep from the first point, 4 % padding, so the curve grows into it
  const std::vector<double>& values = spec_.sweep.values;
  double lo = INFINITY, hi = -INFINITY;
  for (double v : values) {
    const double x = study::sweepCurveX(spec_, panel, v);
    lo = std::min(lo, x), hi = std::max(hi, x);
  }
  if (!plot.axes.xlim && !plot.axes.xlog && hi > lo) plot.axes.xlim = std::make_pair(lo - 0.04 * (hi - lo), hi + 0.04 * (hi - lo));
  for (size_t c = 0; c < plot.series.size(); ++c) plot.series[c].color = kCurveColors[c % 3];
  // the current value: a solid mark, and a large red marker on a point at exactly that value
  if (const auto now = sweptValue()) {
    plot.marks.push_back({study::sweepCurveX(spec_, panel, *now), "", kCurrent, false});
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
  ui_->makeCurrent();
  const ImVec4 bg = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
  const viz::PlotArea a = drawPanelPlot(frame, *sweep_window_, *sweep_rect_, plot, {bg.x, bg.y, bg.z, 1}, 1.1f * ui_scale_);

  // where each value's point went, for clicks (the first series; axis units are log10 on log axes)
  const viz::PlotSeries& s = plot.series.front();
  const auto axis = [](double v, bool log) { return log ? std::log10(v) : v; };
  for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
    const double u = (axis(s.x[i], plot.axes.xlog) - a.world.xmin) / (a.world.xmax - a.world.xmin);
    const double w = (axis(s.y[i], plot.axes.ylog) - a.world.ymin) / (a.world.ymax - a.world.ymin);
    sweep_points_px_.push_back({static_cast<float>(a.area.x + u * a.area.w), static_cast<float>(a.area.y + (1 - w) * a.area.h)});
  }
}

}  // namespace ambient::viewer
