// Figure panels in the plane: the paths and snapshot kinds (each system draws its own, through
// its entry), and the parts they share: start and end markers, equal-aspect axes.
#include <cmath>
#include <memory>

#include "scene/scene_error.h"
#include "study/errors.h"
#include "study/figure_panels.h"
#include "study/system.h"
#include "viz/style.h"

namespace ambient::study {

viz::PlotSeries marker(double x, double y, viz::Color c, float radius_pt) {
  viz::PlotSeries m;
  m.x = {x};
  m.y = {y};
  m.color = c;
  m.line = false;
  m.markers = true;
  m.marker_pt = radius_pt;
  return m;
}

// start (white, ringed) and end (ink) markers of one path, never an agent's hue; the first
// pair gets legend entries
void addEnds(PanelPlot& out, const viz::PlotSeries& path, bool& labelled) {
  if (path.x.empty()) return;
  viz::PlotSeries s = marker(path.x.front(), path.y.front(), viz::palette::kStart, 3.2f);
  viz::PlotSeries e = marker(path.x.back(), path.y.back(), viz::palette::kEnd, 3.2f);
  s.marker_edge = viz::palette::kEnd;
  s.marker_edge_pt = 1.1f;
  if (!labelled) {
    s.label = "start";
    e.label = "end";
    labelled = true;
  }
  out.add(s, "");
  out.add(e, "");
}

// equal-aspect axes for paths in the plane
PanelPlot pathsAxes(const scene::PanelSpec& panel) {
  PanelPlot out;
  out.plot.axes = panelAxes(panel);
  out.plot.axes.equal_aspect = true;
  if (out.plot.axes.xlabel.empty()) out.plot.axes.xlabel = "x";
  if (out.plot.axes.ylabel.empty()) out.plot.axes.ylabel = "y";
  return out;
}

PanelPlot pathsPanel(const PanelContext& ctx) {
  const SystemEntry& system = systemOf(ctx.spec);
  if (!system.paths_panel)
    throw scene::SceneError(ctx.spec.path + ": [[figure.panel]] " + std::to_string(ctx.number) +
                            ": kind = \"paths\" is not drawn for " + ctx.spec.system + " scenes");
  return system.paths_panel(ctx, panelRuns(ctx));
}

PanelPlot snapshotPanel(const PanelContext& ctx) {
  const SystemEntry& system = systemOf(ctx.spec);
  if (!system.snapshot_panel)
    throw scene::SceneError(ctx.spec.path + ": [[figure.panel]] " + std::to_string(ctx.number) +
                            ": kind = \"snapshot\" draws vortex scenes only");
  return system.snapshot_panel(ctx);
}

}  // namespace ambient::study
