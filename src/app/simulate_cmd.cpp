// `ambient simulate`: the run as a CSV table (no GL), or the [sweep] metric of one point.
#include <cmath>
#include <cstdio>

#include "app/commands.h"
#include "app/errors.h"
#include "scene/limits.h"
#include "scene/load_scene.h"
#include "study/csv_writer.h"
#include "study/metric.h"
#include "study/simulate_tables.h"

namespace ambient::app {
using namespace ambient::study;
namespace {

void printMetric(const scene::SceneSpec& spec, const std::string& csv) {
  const std::vector<std::string> cols = metricColumns(spec);
  const std::vector<double> values = evaluateMetric(spec);
  if (!csv.empty()) {
    CsvWriter out(csv, cols);
    out.row(values);
    out.commit();
    return;
  }
  for (size_t i = 0; i < cols.size(); ++i)
    std::printf("%s = %s\n", cols[i].c_str(), formatNumber(values[i]).c_str());
}

}  // namespace

int runSimulate(const SimulateArgs& args) {
  const scene::SceneSpec spec = scene::loadScene(args.scene, args.sets);
  if (args.metric) {
    if (!spec.sweep.present)
      throw UsageError("--metric needs a [sweep] section in " + args.scene + " naming the metric");
    printMetric(spec, args.csv);
    return kOk;
  }
  if (args.csv.empty()) throw UsageError("simulate needs --csv PATH (or --metric)");
  if (!(args.every > 0) || !std::isfinite(args.every))
    throw UsageError("--every must be > 0 (seconds between rows)");
  const double every = args.every;
  const double rows = spec.simulate.t_end / every + 1;
  if (rows > scene::kMaxCsvRows) {
    char text[160];
    std::snprintf(text, sizeof text, "--every %g over [simulate] t_end = %g s gives %.3g rows, more than the %ld rows ambient writes: use a larger --every",
                  every, spec.simulate.t_end, rows, scene::kMaxCsvRows);
    throw UsageError(text);
  }
  writeTables(spec, every, args.csv, args.vortices_csv, args.ejections_csv);
  return kOk;
}

}  // namespace ambient::app
