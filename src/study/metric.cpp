// Metrics of a scene point: mean forward speed (Figs 3.5, 3.6) or asymptotic headings (Fig 4.3).
#include "study/metric.h"

#include "study/builtin_systems.h"
#include "study/csv_writer.h"
#include "study/errors.h"
#include "sim/beanie_metrics.h"

namespace ambient::study {

scene::SceneSpec sweepPointSpec(const scene::SceneDocument& doc, std::vector<std::string> sets,
                                const scene::SweepSpec& sweep, double value) {
  sets.push_back(sweep.parameter + "=" + formatNumber(value));
  try {
    return doc.spec(sets);
  } catch (const scene::SceneError& e) {
    std::string why = e.what();
    const std::string prefix = "--set " + sets.back() + ": ";
    if (why.rfind(prefix, 0) == 0) why = why.substr(prefix.size());
    throw scene::SceneError(sweep.parameter_where + ": [sweep] parameter '" + sweep.parameter + "': " + why);
  }
}

std::vector<std::string> metricColumns(const scene::SceneSpec& spec) {
  const SystemEntry& system = systemOf(spec);
  if (!system.metric_columns) throw UsageError(spec.path + ": [sweep] metrics are not defined for " + spec.system + " scenes");
  return system.metric_columns(spec);
}

std::vector<double> evaluateMetric(const scene::SceneSpec& spec) {
  const SystemEntry& system = systemOf(spec);
  if (!system.metric) throw UsageError(spec.path + ": [sweep] metrics are not defined for " + spec.system + " scenes");
  return system.metric(spec);
}

std::vector<std::string> beanieMetricColumns(const scene::SceneSpec& spec) {
  if (spec.sweep.metric == scene::SweepMetric::MeanForwardSpeed) return {"xi_mean", "T"};
  std::vector<std::string> cols;
  for (size_t i = 0; i < spec.beanie().beanies.size(); ++i)
    cols.push_back("theta" + std::to_string(i + 1) + "_inf");
  for (const char* c : {"dtheta", "t_settle", "converged"}) cols.push_back(c);
  return cols;
}

std::vector<double> evaluateBeanieMetric(const scene::SceneSpec& spec) {
  const scene::SweepSpec& w = spec.sweep;
  const sim::IntegratorOptions opts = spec.simulate.integrator();
  if (w.metric == scene::SweepMetric::MeanForwardSpeed) {
    const sim::ForwardSpeedResult r =
        sim::meanForwardSpeed(spec.beanie(), opts, w.T, w.periods, w.frame, w.beanie - 1);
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
