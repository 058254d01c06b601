// Figure panels in the plane: paths of beanies or of the cylinder and its vortices (start
// white ringed, end ink), and flow-field snapshots under equal-aspect axes.
#include <cmath>
#include <memory>

#include "study/builtin_systems.h"
#include "study/errors.h"
#include "study/figure_panels.h"
#include "study/run_sampler.h"
#include "sim/parallel.h"
#include "sim/vortex_system.h"
#include "viz/style.h"
#include "viz/vortex_view.h"

namespace ambient::study {
namespace {

constexpr long kSamples = 2000;  // intervals per path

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

// beanie centres, world frame (or relative to the platform when [view] frame = "platform")
std::vector<viz::PlotSeries> beaniePaths(const scene::SceneSpec& spec) {
  auto sampler = makeSampler(spec);
  const int n = static_cast<int>(spec.beanie().beanies.size());
  const bool relative = spec.view.frame == "platform";
  const int xp = sampler->column("xp"), yp = sampler->column("yp");
  std::vector<viz::PlotSeries> paths(n);
  std::vector<double> row;
  for (double t : sampleTimes(0, spec.simulate.t_end, kSamples)) {
    sampler->sample(t, row);
    for (int i = 0; i < n; ++i) {
      const int xi = sampler->column("x" + std::to_string(i + 1));
      paths[i].x.push_back(row[xi] + (relative ? 0 : row[xp]));
      paths[i].y.push_back(row[xi + 1] + (relative ? 0 : row[yp]));
    }
  }
  return paths;
}

// the cylinder's centre and every vortex (born at its ejection), world frame
struct VortexPaths {
  viz::PlotSeries body;
  std::vector<viz::PlotSeries> vortices;
  std::vector<double> kappa;
};
VortexPaths vortexPaths(const scene::SceneSpec& spec) {
  sim::VortexRun run(spec.vortex(), spec.simulate.integrator());
  VortexPaths out;
  for (double t : sampleTimes(0, spec.simulate.t_end, kSamples)) {
    if (!run.advanceTo(t))
      throw SimulationError("simulation of " + spec.path + " failed: " + run.status().message);
    const sim::VortexState& s = run.state();
    out.body.x.push_back(s.centre().real());
    out.body.y.push_back(s.centre().imag());
    for (int k = static_cast<int>(out.vortices.size()); k < s.size(); ++k) {
      out.vortices.emplace_back();
      out.kappa.push_back(s.kappa()[k]);
    }
    for (int k = 0; k < s.size(); ++k) {
      out.vortices[k].x.push_back(s.x()[k]);
      out.vortices[k].y.push_back(s.y()[k]);
    }
  }
  return out;
}

void addVortexPaths(PanelPlot& out, VortexPaths paths, const std::string& prefix, bool& ends) {
  // vortices thin, by sign; the cylinder's centre on top
  bool pos = false, neg = false;
  for (size_t k = 0; k < paths.vortices.size(); ++k) {
    viz::PlotSeries& v = paths.vortices[k];
    const bool positive = paths.kappa[k] >= 0;
    v.color = positive ? viz::palette::kPositive : viz::palette::kNegative;
    v.width_pt = 0.9f;
    if (positive && !pos) v.label = "κ > 0", pos = true;
    if (!positive && !neg) v.label = "κ < 0", neg = true;
    const std::string name = prefix + "vortex " + std::to_string(k + 1);
    out.add(v, name);
    // ends of a few vortices (an impact) help; of a hundred (a controlled run) they clutter
    if (paths.vortices.size() <= 4) addEnds(out, v, ends);
  }
  paths.body.color = viz::palette::kInk;
  paths.body.width_pt = 1.8f;
  paths.body.label = prefix.empty() ? "cylinder" : prefix + "cylinder";
  out.add(paths.body, prefix + "cylinder");
  addEnds(out, paths.body, ends);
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

}  // namespace

PanelPlot pathsPanel(const PanelContext& ctx) {
  const SystemEntry& system = systemOf(ctx.spec);
  if (!system.paths_panel)
    throw scene::SceneError(ctx.spec.path + ": [[figure.panel]] " + std::to_string(ctx.number) +
                            ": kind = \"paths\" is not drawn for " + ctx.spec.system + " scenes");
  return system.paths_panel(ctx, panelRuns(ctx));
}

// one run per family value, in parallel
PanelPlot vortexPathsPanel(const PanelContext& ctx, const std::vector<PanelRun>& runs) {
  PanelPlot out = pathsAxes(ctx.panel);
  bool ends = false;
  std::vector<VortexPaths> paths(runs.size());
  sim::parallelFor(static_cast<int>(runs.size()), 0, [&](int r) { paths[r] = vortexPaths(runs[r].spec); });
  for (size_t r = 0; r < runs.size(); ++r)
    addVortexPaths(out, paths[r], runs[r].label.empty() ? "" : runs[r].label + ": ", ends);
  return out;
}

PanelPlot beaniePathsPanel(const PanelContext& ctx, const std::vector<PanelRun>& runs) {
  PanelPlot out = pathsAxes(ctx.panel);
  bool ends = false;
  std::vector<std::vector<viz::PlotSeries>> paths(runs.size());
  sim::parallelFor(static_cast<int>(runs.size()), 0, [&](int r) { paths[r] = beaniePaths(runs[r].spec); });
  int colour = 0;
  for (size_t r = 0; r < runs.size(); ++r) {
    const int n = static_cast<int>(paths[r].size());
    for (int i = 0; i < n; ++i) {
      viz::PlotSeries& s = paths[r][i];
      // a [[beanie]] label names the beanie, else its number does
      const std::vector<std::string>& labels = runs[r].spec.view.labels;
      const std::string named = i < static_cast<int>(labels.size()) ? labels[i] : "";
      const std::string who = !named.empty() ? named : n > 1 ? "beanie " + std::to_string(i + 1) : "beanie";
      const bool say_who = n > 1 || !named.empty();
      s.label = runs[r].label.empty() ? (say_who ? who : "") : runs[r].label + (say_who ? ", " + who : "");
      s.color = viz::agentColor(ctx.spec.view, colour++);
      s.width_pt = 1.5f;
      out.add(s, s.label.empty() ? who : s.label);
      addEnds(out, s, ends);
    }
  }
  return out;
}

PanelPlot snapshotPanel(const PanelContext& ctx) {
  const SystemEntry& system = systemOf(ctx.spec);
  if (!system.snapshot_panel)
    throw scene::SceneError(ctx.spec.path + ": [[figure.panel]] " + std::to_string(ctx.number) +
                            ": kind = \"snapshot\" draws vortex scenes only");
  return system.snapshot_panel(ctx);
}

PanelPlot vortexSnapshotPanel(const PanelContext& ctx) {
  // the run up to the snapshot time, recording trails on the way
  auto spec = std::make_shared<scene::SceneSpec>(panelRuns(ctx).front().spec);
  const double at = ctx.panel.at >= 0 ? ctx.panel.at : spec->simulate.t_end;
  spec->view.overlay = false;
  // a snapshot panel frames the path as a whole (the group camera is for videos)
  if (spec->view.camera.mode == scene::CameraMode::Group) spec->view.camera.mode = scene::CameraMode::Fit;
  // a snapshot shows the flow, not the path markers (unless the scene lists layers)
  scene::LayerSet& layers = spec->view.layers;
  if (!layers.listed)
    for (const char* l : {"flow", "streamlines", "trails", "vortices", "body"}) layers.set(l);
  if (!spec->view.streamlines) layers.set("streamlines", false);
  auto view = std::make_shared<viz::VortexView>(spec->view, spec->vortex().ejection, spec->title,
                                                spec->render.scale, 1, 1);
  view->setPointScale(0.5f * ctx.px_per_pt);
  sim::VortexRun run(spec->vortex(), spec->simulate.integrator());
  auto history = std::make_shared<viz::VortexHistory>();
  viz::VortexExtents extents;
  for (double t : sampleTimes(0, at, 600)) {
    if (!run.advanceTo(t))
      throw SimulationError("simulation of " + spec->path + " failed: " + run.status().message);
    history->add({t, run.state()});
    extents.add(t, run.state());
  }
  view->setExtents(extents);

  // equal-aspect axes around the camera's view; the picture goes under them
  PanelPlot out;
  out.plot.axes = panelAxes(ctx.panel);
  out.plot.axes.equal_aspect = true;
  out.plot.axes.grid = false;
  const viz::WorldRect cam = view->camera(at, run.state(), 0.85 * ctx.aspect);
  if (!out.plot.axes.xlim) out.plot.axes.xlim = std::make_pair(cam.xmin, cam.xmax);
  if (!out.plot.axes.ylim) out.plot.axes.ylim = std::make_pair(cam.ymin, cam.ymax);
  if (out.plot.axes.title.empty()) out.plot.axes.title = "t = " + viz::fixed(at, 2);
  out.underlay = [spec, view, history, at](viz::Frame& frame, const viz::PlotArea& area) {
    viz::Panel p;
    p.viewport = area.area;
    p.world = area.world;
    view->drawPanel(p, *history, at);
    auto& items = frame.panels[area.panel].items;
    items.insert(items.begin(), p.items.begin(), p.items.end());
  };
  return out;
}

}  // namespace ambient::study
