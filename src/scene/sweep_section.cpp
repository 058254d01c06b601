// [sweep]: one parameter stepped over values, a metric per point (thesis Figs 3.5, 3.6, 4.3).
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

  // the metric and its options
  w.drive_frequency = w.parameter == "platform.omega";
  w.metric = s.choice("metric", "mean_forward_speed", {"mean_forward_speed", "asymptotic_headings"}) ==
                     "asymptotic_headings"
                 ? SweepMetric::AsymptoticHeadings
                 : SweepMetric::MeanForwardSpeed;
  w.T = s.number("T", w.T, Range::Positive, kMaxSeconds);
  w.periods = s.integer("periods", w.periods, 1, 100000);
  w.frame = s.choice("frame", "platform", {"platform", "world"}) == "world" ? sim::SpeedFrame::World
                                                                             : sim::SpeedFrame::Platform;
  const bool metrics = system(spec).sweep_metrics;
  const int n = metrics ? static_cast<int>(spec.beanie().beanies.size()) : 1;
  w.beanie = s.integer("beanie", w.beanie, 1, std::max(1, n));
  w.tol = s.number("tol", w.tol, Range::Positive, kMaxMagnitude);
  w.t_max = s.number("t_max", w.t_max, Range::Positive, kMaxSeconds);
  if (!metrics)
    s.fail("metric", "[sweep] metrics are defined for beanie scenes only");
  s.finish();
}

}  // namespace ambient::scene
