// Metrics of a scene point: mean forward speed (Figs 3.5, 3.6) or asymptotic headings (Fig 4.3).
#include "study/metric.h"

#include "study/system.h"
#include "study/csv_writer.h"
#include "study/errors.h"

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

}  // namespace ambient::study
