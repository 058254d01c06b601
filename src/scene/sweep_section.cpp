// [sweep]: one parameter stepped over values, a metric per point (thesis Figs 3.5, 3.6, 4.3).
#include <algorithm>
#include <cmath>
#include <string>

#include "scene/limits.h"
#include "scene/sections.h"
#include "scene/system_sections.h"

namespace ambient::scene {
namespace {

std::string tooManyPoints(const std::string& key, double n) {
  return "'" + key + "' in [sweep] has " + (n < 1e9 ? std::to_string(long(n)) : std::string("over 1e9")) +
         " points, more than the " + std::to_string(kMaxSweepPoints) + " a sweep may have (each is a whole run)";
}

// numpy-style linspace / logspace (base-10 exponents), end points included
std::vector<double> spaced(Section& s, const std::string& key, bool log) {
  const std::vector<double> v = s.numbers(key, 3, 3);
  const double n = v[2];
  if (n < 1 || n != std::floor(n))
    s.fail(key, "the third entry of '" + key + "' is the number of points: a whole number >= 1");
  if (n > kMaxSweepPoints) s.fail(key, tooManyPoints(key, n));
  std::vector<double> out;
  const int count = static_cast<int>(n);
  for (int i = 0; i < count; ++i) {
    const double f = count == 1 ? 0.0 : static_cast<double>(i) / (count - 1);
    const double x = v[0] + f * (v[1] - v[0]);
    out.push_back(log ? std::pow(10.0, x) : x);
  }
  return out;
}

// every registered system's metrics, in registration order
std::vector<std::string> allMetrics() {
  std::vector<std::string> out;
  for (const std::string& name : systemNames())
    for (const std::string& m : findSystemSections(name)->sweep_metrics)
      if (std::find(out.begin(), out.end(), m) == out.end()) out.push_back(m);
  return out;
}

}  // namespace

void readSweep(Section& top, SceneSpec& spec) {
  Section s = top.table("sweep");
  SweepSpec& w = spec.sweep;
  w.present = s.present();
  if (!w.present) return;
  if (!s.has("parameter")) s.fail("parameter", "[sweep] needs 'parameter' (e.g. \"platform.omega\")");
  w.parameter = s.text("parameter", "");
  w.parameter_where = s.where("parameter");

  // exactly one of linspace, logspace, values
  const int given = s.has("linspace") + s.has("logspace") + s.has("values");
  if (given != 1)
    s.fail("parameter", "[sweep] needs exactly one of 'linspace = [a, b, n]', 'logspace = [a, b, n]' "
                        "or 'values = [...]'");
  if (s.has("linspace")) w.values = spaced(s, "linspace", false);
  else if (s.has("logspace")) w.values = spaced(s, "logspace", true);
  else w.values = s.numbers("values", 1);
  if (w.values.size() > kMaxSweepPoints) s.fail("values", tooManyPoints("values", double(w.values.size())));

  // the metric (one the system measures) and its options
  const SystemSections& sys = system(spec);
  const std::vector<std::string>& mine = sys.sweep_metrics;
  w.metric = s.choice("metric", mine.empty() ? "mean_forward_speed" : mine.front(), allMetrics());
  w.T = s.number("T", w.T, Range::Positive, kMaxSeconds);
  w.periods = s.integer("periods", w.periods, 1, 100000);
  w.frame = s.choice("frame", "platform", {"platform", "world"});
  const int n = sys.sweep_agents ? sys.sweep_agents(spec) : 1;
  w.beanie = s.integer("beanie", w.beanie, 1, std::max(1, n));
  w.tol = s.number("tol", w.tol, Range::Positive, kMaxMagnitude);
  w.t_max = s.number("t_max", w.t_max, Range::Positive, kMaxSeconds);
  if (mine.empty()) s.fail("metric", "[sweep] metrics are not defined for " + spec.system + " scenes");
  if (std::find(mine.begin(), mine.end(), w.metric) == mine.end()) {
    std::string list;
    for (const std::string& m : mine) list += (list.empty() ? "" : ", ") + m;
    s.fail("metric", "metric = \"" + w.metric + "\" in [sweep] is not measured in " + spec.system +
                         " scenes (their metrics: " + list + ")");
  }
  if (sys.finish_sweep) sys.finish_sweep(spec);
  s.finish();
}

}  // namespace ambient::scene
