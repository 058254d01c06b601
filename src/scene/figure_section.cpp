// [figure] and its [[figure.panel]]s: plots and snapshots composed into one still.
#include <cmath>

#include "scene/limits.h"
#include "scene/sections.h"
#include "scene/system_sections.h"

namespace ambient::scene {
namespace {

void readPanel(Section& s, const SceneSpec& spec, PanelSpec& p) {
  const std::string kind = s.choice("kind", system(spec).default_panel, {"timeseries", "sweep", "paths", "snapshot"});
  p.kind = kind == "sweep" ? PanelKind::Sweep : kind == "paths" ? PanelKind::Paths
           : kind == "snapshot" ? PanelKind::Snapshot : PanelKind::Timeseries;
  if (p.kind == PanelKind::Sweep && !spec.sweep.present)
    s.fail("kind", "a kind = \"sweep\" panel needs a [sweep] section in the scene");
  p.title = s.text("title", "");
  p.xlabel = s.text("xlabel", "");
  p.ylabel = s.text("ylabel", "");
  p.xlog = s.boolean("xlog", false);
  p.ylog = s.boolean("ylog", false);
  p.xlim = s.numbers("xlim", 2, 2, Range::Any, kMaxPlotValue);
  p.ylim = s.numbers("ylim", 2, 2, Range::Any, kMaxPlotValue);
  p.series = s.texts("series");
  if (p.kind == PanelKind::Timeseries && p.series.empty())
    s.fail("series", "a timeseries panel needs series = [\"...\"] (columns of ambient simulate --csv)");
  p.labels = s.texts("labels");
  p.set = s.texts("set");
  p.family = s.text("family", "");
  p.values = s.numbers("values");
  if (p.values.size() > kMaxFamilyRuns)
    s.fail("values", "'values' has " + std::to_string(p.values.size()) + " entries, more than the " +
                         std::to_string(kMaxFamilyRuns) + " runs a panel's family may have");
  if (!p.family.empty() && p.values.empty())
    s.fail("family", "'family' needs 'values' = [...] (one run per value)");
  for (const std::string& m : s.texts("marks")) {
    if (m != "omega_nat" && m != "omega_mod")
      s.fail("marks", "unknown mark '" + m + "' (known: omega_nat, omega_mod)");
    p.marks.push_back(m == "omega_nat" ? SweepMark::OmegaNat : SweepMark::OmegaMod);
  }
  p.t = s.numbers("t", 2, 2, Range::NonNegative, kMaxSeconds);
  if (!p.t.empty() && !(p.t[0] < p.t[1])) s.fail("t", "'t' must be [t0, t1] with t0 < t1");
  p.at = s.number("at", -1, Range::Any, kMaxSeconds);
  const std::string y = s.choice("y", "", {"", "xi_mean", "theta_inf", "dtheta"});
  if (y.empty()) p.y = spec.sweep.metric == "asymptotic_headings" ? SweepY::ThetaInf : SweepY::XiMean;
  else p.y = y == "theta_inf" ? SweepY::ThetaInf : y == "dtheta" ? SweepY::DTheta : SweepY::XiMean;
  p.x = s.choice("x", "", {"", "M/m"}) == "M/m" ? SweepX::MassRatio : SweepX::Parameter;
  s.finish();
}

}  // namespace

void readFigure(Section& top, SceneSpec& spec) {
  Section s = top.table("figure");
  FigureSpec& f = spec.figure;
  f.present = s.present();
  if (!f.present) return;
  f.width_in = s.number("width_in", f.width_in, Range::Positive, kMaxFigureInches);
  f.height_in = s.number("height_in", f.height_in, Range::Positive, kMaxFigureInches);
  f.dpi = s.number("dpi", f.dpi, Range::Positive, 8192);
  if (f.width_in * f.dpi > 8192 || f.height_in * f.dpi > 8192)
    s.fail("dpi", "the figure would be larger than 8192 px: lower dpi or the size");
  f.title = s.text("title", "");
  f.columns = s.integer("columns", 0, 0, 16);
  for (Section& p : s.tables("panel")) {
    PanelSpec panel;
    readPanel(p, spec, panel);
    f.panels.push_back(panel);
  }
  if (f.panels.empty()) s.fail("panel", "[figure] needs at least one [[figure.panel]]");
  s.finish();
}

}  // namespace ambient::scene
