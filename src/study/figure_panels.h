#pragma once
// The kinds of figure panel (internal to app/): each runs the simulations it needs and returns
// a viz::Plot, the data name of each series (for --data), and optionally a drawing to put
// under the axes (a flow field).
#include <functional>
#include <string>
#include <vector>

#include "scene/load_scene.h"
#include "viz/plot.h"

namespace ambient::study {

struct PanelContext {
  const scene::SceneDocument& doc;
  const std::vector<std::string>& sets;   // the command line's --set options
  const scene::SceneSpec& spec;           // the figure scene itself
  const scene::PanelSpec& panel;
  int number;                             // 1-based, for messages
  float px_per_pt;
  double aspect;                          // width / height of the panel's rectangle
};

struct PanelPlot {
  viz::Plot plot;
  std::vector<std::string> names;         // per series: its name in the data CSV ("" = not saved)
  std::function<void(viz::Frame&, const viz::PlotArea&)> underlay;
  void add(viz::PlotSeries s, std::string name) {
    plot.series.push_back(std::move(s));
    names.push_back(std::move(name));
  }
};

// Series of one group (a run) that lie on top of each other (every y within 1 % of the plot's
// y range) share one legend entry, "x_c ≈ y_c" (names: per series, its name in the entry), and
// one colour; the hidden series keeps its data.
void mergeCoincidentSeries(viz::Plot& plot, const std::vector<std::string>& names,
                           const std::vector<int>& group);

PanelPlot buildPanel(const PanelContext& ctx);
PanelPlot timeseriesPanel(const PanelContext& ctx);
PanelPlot sweepPanel(const PanelContext& ctx);
PanelPlot pathsPanel(const PanelContext& ctx);
PanelPlot snapshotPanel(const PanelContext& ctx);

// the specs of a panel's runs: one, or one per family value, with their legend labels
struct PanelRun {
  scene::SceneSpec spec;
  std::string label;
};
std::vector<PanelRun> panelRuns(const PanelContext& ctx);

// axes common to every kind: titles, labels, log scales, limits
viz::PlotAxes panelAxes(const scene::PanelSpec& panel);

// "platform.omega" -> "ω", "beanie.2.phi" -> "φ": how a key reads in a legend or caption
std::string prettyKey(const std::string& key);

// the parts of paths panels (figure_paths.cpp): intervals per path, a one-point marker series,
// start (white, ringed) and end (ink) markers of a path (the first pair gets legend entries),
// equal-aspect axes
constexpr long kPathSamples = 2000;
viz::PlotSeries marker(double x, double y, viz::Color c, float radius_pt);
void addEnds(PanelPlot& out, const viz::PlotSeries& path, bool& labelled);
PanelPlot pathsAxes(const scene::PanelSpec& panel);

// A sweep plot (sweep panels, the sweep animation): the metric against spec.sweep's parameter.
struct SweepPlotContext {
  const scene::SceneSpec& spec;             // sweep values, colours
  const sim::BeanieSystemSpec& beanies;     // m_1 for "M/m", ω_nat/ω_mod of beanie 1, the count
  const std::string& label;                 // the ξ_mean series' name ("" = "ξ_{mean}")
  const scene::PanelSpec& panel;            // axes, x, y and marks
};
// One series per plotted column of `results` (evaluateMetric rows for the first
// results.size() sweep values), the marks panel.marks names and the ω_nat..ω_mod band.
PanelPlot sweepPlot(const SweepPlotContext& ctx, const std::vector<std::vector<double>>& results);

}  // namespace ambient::study
