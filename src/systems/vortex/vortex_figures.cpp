// Vortex figure parts: paths panels (the cylinder and every vortex) and flow-field snapshots.
#include <memory>

#include "sim/parallel.h"
#include "sim/vortex_system.h"
#include "study/errors.h"
#include "study/figure_panels.h"
#include "study/run_sampler.h"
#include "systems/vortex/vortex_parts.h"
#include "systems/vortex/vortex_view.h"
#include "viz/style.h"

namespace ambient::study {
namespace {

// the cylinder's centre and every vortex (born at its ejection), world frame
struct VortexPaths {
  viz::PlotSeries body;
  std::vector<viz::PlotSeries> vortices;
  std::vector<double> kappa;
};
VortexPaths vortexPaths(const scene::SceneSpec& spec) {
  sim::VortexRun run(spec.vortex(), spec.simulate.integrator());
  VortexPaths out;
  for (double t : sampleTimes(0, spec.simulate.t_end, kPathSamples)) {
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

}  // namespace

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
