// Beanie figure parts: paths panels (the beanie centres of each run) and the sweep metrics
// (mean forward speed, Figs 3.5, 3.6; asymptotic headings, Fig 4.3).
#include "sim/beanie_metrics.h"
#include "sim/parallel.h"
#include "study/errors.h"
#include "study/figure_panels.h"
#include "study/run_sampler.h"
#include "systems/beanie/beanie_parts.h"
#include "viz/style.h"

namespace ambient::study {
namespace {

// beanie centres, world frame (or relative to the platform when [view] frame = "platform")
std::vector<viz::PlotSeries> beaniePaths(const scene::SceneSpec& spec) {
  auto sampler = makeSampler(spec);
  const int n = static_cast<int>(spec.beanie().beanies.size());
  const bool relative = spec.view.frame == "platform";
  const int xp = sampler->column("xp"), yp = sampler->column("yp");
  std::vector<viz::PlotSeries> paths(n);
  std::vector<double> row;
  for (double t : sampleTimes(0, spec.simulate.t_end, kPathSamples)) {
    sampler->sample(t, row);
    for (int i = 0; i < n; ++i) {
      const int xi = sampler->column("x" + std::to_string(i + 1));
      paths[i].x.push_back(row[xi] + (relative ? 0 : row[xp]));
      paths[i].y.push_back(row[xi + 1] + (relative ? 0 : row[yp]));
    }
  }
  return paths;
}

}  // namespace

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

std::vector<std::string> beanieMetricColumns(const scene::SceneSpec& spec) {
  if (spec.sweep.metric == "mean_forward_speed") return {"xi_mean", "T"};
  std::vector<std::string> cols;
  for (size_t i = 0; i < spec.beanie().beanies.size(); ++i)
    cols.push_back("theta" + std::to_string(i + 1) + "_inf");
  for (const char* c : {"dtheta", "t_settle", "converged"}) cols.push_back(c);
  return cols;
}

std::vector<double> evaluateBeanieMetric(const scene::SceneSpec& spec) {
  const scene::SweepSpec& w = spec.sweep;
  const sim::IntegratorOptions opts = spec.simulate.integrator();
  if (w.metric == "mean_forward_speed") {
    const sim::SpeedFrame frame = w.frame == "world" ? sim::SpeedFrame::World : sim::SpeedFrame::Platform;
    const sim::ForwardSpeedResult r = sim::meanForwardSpeed(spec.beanie(), opts, w.T, w.periods, frame, w.beanie - 1);
    if (!r.ok) throw SimulationError(spec.path + ": " + r.error);
    return {r.xi_mean, r.T};
  }
  const sim::HeadingsResult r = sim::asymptoticHeadings(spec.beanie(), opts, w.tol, w.t_max);
  if (!r.ok) throw SimulationError(spec.path + ": " + r.error);
  std::vector<double> out = r.theta_inf;
  out.push_back(r.dtheta);
  out.push_back(r.t_settle);
  out.push_back(r.converged ? 1 : 0);
  return out;
}

}  // namespace ambient::study
