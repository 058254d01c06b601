// Figure panels: the runs behind each panel, time series and sweep plots.
#include "study/figure_panels.h"

#include <cmath>

#include "study/csv_writer.h"
#include "study/errors.h"
#include "study/metric.h"
#include "study/run_sampler.h"
#include "sim/parallel.h"
#include "viz/style.h"

namespace ambient::study {
namespace {

// "J_LT1" -> "J_{LT}" (one beanie) or "J_{LT,1}"; "theta2" -> "θ_2"
std::string prettyColumn(const std::string& column, int beanies) {
  // names of the vortex and platform columns as the axis labels write them
  static const std::vector<std::pair<std::string, std::string>> whole = {
      {"xc", "x_c"}, {"yc", "y_c"}, {"xp", "x_p"}, {"yp", "y_p"}, {"Lx", "L_x"}, {"Ly", "L_y"},
      {"J_X", "J_X"}, {"J_Y", "J_Y"}, {"n_vortices", "vortices"}, {"min_gap", "min gap"}};
  for (const auto& [c, pretty] : whole)
    if (column == c) return pretty;
  static const std::vector<std::pair<std::string, std::string>> bases = {
      {"J_LT", "J_{LT"}, {"J_RW", "J_{RW"}, {"theta", "θ"}, {"phi", "φ"}, {"xi", "ξ"}, {"x", "x"}, {"y", "y"}};
  for (const auto& [b, pretty] : bases) {
    if (column.rfind(b, 0) != 0 || column.size() == b.size()) continue;
    const std::string idx = column.substr(b.size());
    if (idx.find_first_not_of("0123456789") != std::string::npos) continue;
    const bool braced = pretty.back() != '}' && pretty.find('{') != std::string::npos;
    if (braced) return pretty + (beanies > 1 ? "," + idx : "") + "}";
    return beanies > 1 ? pretty + "_" + idx : pretty;
  }
  return column;
}

// whether two series of the same x lie on top of each other: every y within `tol`
bool coincide(const viz::PlotSeries& a, const viz::PlotSeries& b, double tol) {
  if (a.x != b.x || a.y.size() != b.y.size()) return false;
  for (size_t i = 0; i < a.y.size(); ++i)
    if (!(std::abs(a.y[i] - b.y[i]) <= tol)) return false;
  return true;
}

}  // namespace

void mergeCoincidentSeries(viz::Plot& plot, const std::vector<std::string>& names,
                           const std::vector<int>& group) {
  // a line hidden under another one (within about a line's width: 1 % of the y range) gets no
  // legend entry of its own: the visible one's entry names both ("x_c ≈ y_c"), and the hidden
  // one takes its colour (it is drawn on top)
  double lo = INFINITY, hi = -INFINITY;
  for (const viz::PlotSeries& s : plot.series)
    for (double y : s.y)
      if (std::isfinite(y)) lo = std::min(lo, y), hi = std::max(hi, y);
  const double tol = hi > lo ? 1e-2 * (hi - lo) : 0;
  for (size_t j = 0; j < plot.series.size(); ++j)
    for (size_t k = 0; k < j; ++k) {
      viz::PlotSeries &a = plot.series[k], &b = plot.series[j];
      if (group[k] != group[j] || a.label.empty() || b.label.empty() || !coincide(a, b, tol)) continue;
      a.label += " ≈ " + names[j];
      b.label.clear();
      b.color = a.color;
      break;
    }
}

std::string prettyKey(const std::string& key) {
  const size_t dot = key.rfind('.');
  const std::string last = dot == std::string::npos ? key : key.substr(dot + 1);
  static const std::vector<std::pair<std::string, std::string>> names = {
      {"omega", "ω"}, {"theta", "θ"}, {"phi", "φ"}, {"kappa", "κ"}, {"impact_angle", "α"},
      {"amplitude", "A"}, {"kd", "K_d"}, {"kp", "K_p"}};
  for (const auto& [k, v] : names)
    if (last == k) return v;
  return last;
}

viz::PlotAxes panelAxes(const scene::PanelSpec& p) {
  viz::PlotAxes a;
  a.title = p.title;
  a.xlabel = p.xlabel;
  a.ylabel = p.ylabel;
  a.xlog = p.xlog;
  a.ylog = p.ylog;
  if (p.xlim.size() == 2) a.xlim = std::make_pair(p.xlim[0], p.xlim[1]);
  if (p.ylim.size() == 2) a.ylim = std::make_pair(p.ylim[0], p.ylim[1]);
  return a;
}

std::vector<PanelRun> panelRuns(const PanelContext& ctx) {
  // the command line, then the panel's own overrides, then the family value
  std::vector<std::string> base = ctx.sets;
  base.insert(base.end(), ctx.panel.set.begin(), ctx.panel.set.end());
  auto spec = [&](const std::vector<std::string>& sets) {
    try {
      return ctx.doc.spec(sets);
    } catch (const scene::SceneError& e) {
      throw scene::SceneError(ctx.spec.path + ": [[figure.panel]] " + std::to_string(ctx.number) + ": " + e.what());
    }
  };
  std::vector<PanelRun> runs;
  if (ctx.panel.family.empty()) {
    runs.push_back({spec(base), ctx.panel.labels.empty() ? "" : ctx.panel.labels[0]});
    return runs;
  }
  for (size_t i = 0; i < ctx.panel.values.size(); ++i) {
    std::vector<std::string> sets = base;
    sets.push_back(ctx.panel.family + "=" + formatNumber(ctx.panel.values[i]));
    const std::string label = i < ctx.panel.labels.size()
                                  ? ctx.panel.labels[i]
                                  : prettyKey(ctx.panel.family) + " = " + formatNumber(ctx.panel.values[i]);
    runs.push_back({spec(sets), label});
  }
  return runs;
}

PanelPlot buildPanel(const PanelContext& ctx) {
  switch (ctx.panel.kind) {
    case scene::PanelKind::Sweep: return sweepPanel(ctx);
    case scene::PanelKind::Paths: return pathsPanel(ctx);
    case scene::PanelKind::Snapshot: return snapshotPanel(ctx);
    case scene::PanelKind::Timeseries: break;
  }
  return timeseriesPanel(ctx);
}

PanelPlot timeseriesPanel(const PanelContext& ctx) {
  const std::vector<PanelRun> runs = panelRuns(ctx);
  const scene::PanelSpec& p = ctx.panel;
  // every run sampled on its own thread at 1500 intervals of the window
  std::vector<std::vector<std::vector<double>>> columns(runs.size());
  std::vector<double> times;
  sim::parallelFor(static_cast<int>(runs.size()), 0, [&](int r) {
    const scene::SceneSpec& s = runs[r].spec;
    const double t0 = p.t.empty() ? 0 : p.t[0], t1 = p.t.empty() ? s.simulate.t_end : p.t[1];
    auto sampler = makeSampler(s);
    std::vector<int> idx;
    for (const std::string& c : p.series) idx.push_back(sampler->column(c));
    columns[r].assign(p.series.size() + 1, {});
    std::vector<double> row;
    for (double t : sampleTimes(t0, t1, 1500)) {
      sampler->sample(t, row);
      columns[r][0].push_back(t);
      for (size_t j = 0; j < idx.size(); ++j) columns[r][j + 1].push_back(row[idx[j]]);
    }
  });

  PanelPlot out;
  out.plot.axes = panelAxes(p);
  if (out.plot.axes.xlabel.empty()) out.plot.axes.xlabel = "t";
  const int beanies = makeSampler(ctx.spec)->agents();
  int colour = 0;
  std::vector<std::string> pretty;  // per series: its column's name, for a merged entry
  std::vector<int> run_of;          // per series: its run
  for (size_t r = 0; r < runs.size(); ++r) {
    for (size_t j = 0; j < p.series.size(); ++j) {
      pretty.push_back(runs.size() == 1 && j < p.labels.size() ? p.labels[j] : prettyColumn(p.series[j], beanies));
      run_of.push_back(static_cast<int>(r));
      viz::PlotSeries s;
      s.x = columns[r][0];
      s.y = columns[r][j + 1];
      const std::string series = runs.size() == 1 && j < p.labels.size() ? p.labels[j] : prettyColumn(p.series[j], beanies);
      s.label = runs.size() == 1 ? series : p.series.size() == 1 ? runs[r].label : runs[r].label + ", " + series;
      s.color = viz::agentColor(ctx.spec.view, colour++);
      s.width_pt = 1.4f;
      out.add(s, runs.size() == 1 ? p.series[j] : runs[r].label + ": " + p.series[j]);
    }
  }
  mergeCoincidentSeries(out.plot, pretty, run_of);
  // a single curve needs no legend: its name goes on the y axis unless one is given
  if (out.plot.series.size() == 1) {
    if (out.plot.axes.ylabel.empty()) out.plot.axes.ylabel = out.plot.series[0].label;
    out.plot.axes.legend = false;
  }
  return out;
}

PanelPlot sweepPanel(const PanelContext& ctx) {
  const scene::SweepSpec& sweep = ctx.spec.sweep;
  const scene::PanelSpec& p = ctx.panel;
  // the panel's base point, then one point per sweep value
  const PanelRun base = panelRuns(ctx).front();
  std::vector<std::string> sets = ctx.sets;
  sets.insert(sets.end(), p.set.begin(), p.set.end());
  std::vector<scene::SceneSpec> points;
  for (double v : sweep.values) points.push_back(sweepPointSpec(ctx.doc, sets, sweep, v));
  std::vector<std::vector<double>> results(points.size());
  sim::parallelFor(static_cast<int>(points.size()), 0, [&](int i) { results[i] = evaluateMetric(points[i]); });
  return sweepPlot({ctx.spec, base.spec.beanie(), base.label, p}, results);
}

PanelPlot sweepPlot(const SweepPlotContext& ctx, const std::vector<std::vector<double>>& results) {
  const scene::SweepSpec& sweep = ctx.spec.sweep;
  const scene::PanelSpec& p = ctx.panel;
  PanelPlot out;
  out.plot.axes = panelAxes(p);
  const double m1 = ctx.beanies.beanies.at(0).m;
  const bool mass_ratio = p.x == scene::SweepX::MassRatio;
  std::vector<double> x;
  for (size_t i = 0; i < results.size() && i < sweep.values.size(); ++i)
    x.push_back(mass_ratio ? sweep.values[i] / m1 : sweep.values[i]);
  if (out.plot.axes.xlabel.empty()) out.plot.axes.xlabel = mass_ratio ? "M/m" : prettyKey(sweep.parameter);

  // which metric columns become series
  const int n = static_cast<int>(ctx.beanies.beanies.size());
  std::vector<std::pair<int, std::string>> cols;
  if (p.y == scene::SweepY::XiMean) cols.push_back({0, ctx.label.empty() ? "ξ_{mean}" : ctx.label});
  else if (p.y == scene::SweepY::DTheta) cols.push_back({n, "θ_2 − θ_1"});
  else
    for (int i = 0; i < n; ++i) cols.push_back({i, "θ_{" + std::to_string(i + 1) + ",∞}"});
  for (size_t c = 0; c < cols.size(); ++c) {
    viz::PlotSeries s;
    s.x = x;
    for (size_t i = 0; i < x.size(); ++i) s.y.push_back(results[i][cols[c].first]);
    s.label = cols[c].second;
    s.color = viz::agentColor(ctx.spec.view, static_cast<int>(c));
    s.markers = true;
    s.marker_pt = 2.2f;
    s.width_pt = 1.2f;
    out.add(s, s.label);
  }
  if (cols.size() == 1) out.plot.axes.legend = false;
  if (out.plot.axes.ylabel.empty() && cols.size() == 1) out.plot.axes.ylabel = cols[0].second;

  // ω_nat = sqrt(k/B) and ω_mod = sqrt(k(B+C)/(BC)) of beanie 1, and the band between them
  const sim::BeanieParams& b = ctx.beanies.beanies.at(0);
  const double w_nat = std::sqrt(b.k / b.B), w_mod = std::sqrt(b.k * (b.B + b.C) / (b.B * b.C));
  bool nat = false, mod = false;
  for (const scene::SweepMark m : p.marks) {
    if (m == scene::SweepMark::OmegaNat) nat = true, out.plot.marks.push_back({w_nat, "ω_{nat}", viz::palette::kMuted, true});
    if (m == scene::SweepMark::OmegaMod) mod = true, out.plot.marks.push_back({w_mod, "ω_{mod}", viz::palette::kMuted, true});
  }
  if (nat && mod) out.plot.bands.push_back({w_nat, w_mod, viz::Color{0.17f, 0.63f, 0.17f, 0.10f}, ""});
  return out;
}

}  // namespace ambient::study
