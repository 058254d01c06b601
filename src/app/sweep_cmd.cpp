// `ambient sweep`: the [sweep] metric at every parameter value, in parallel. Each point is an
// independent run built from the same document, so results do not depend on --jobs.
#include <mutex>

#include "app/commands.h"
#include "app/errors.h"
#include "app/progress.h"
#include "scene/load_scene.h"
#include "sim/parallel.h"
#include "study/csv_writer.h"
#include "study/metric.h"

namespace ambient::app {
using namespace ambient::study;
int runSweep(const SweepArgs& args) {
  const scene::SceneDocument doc(args.scene);
  const scene::SceneSpec base = doc.spec(args.sets);
  if (!base.sweep.present) throw UsageError(args.scene + " has no [sweep] section");
  if (args.csv.empty()) throw UsageError("sweep needs --csv PATH");
  const scene::SweepSpec& sweep = base.sweep;

  // build (and so validate) every point before any work starts
  std::vector<scene::SceneSpec> points;
  for (double v : sweep.values) points.push_back(sweepPointSpec(doc, args.sets, sweep, v));

  std::vector<std::vector<double>> results(points.size());
  Progress progress("sweep", static_cast<long>(points.size()), args.quiet);
  std::mutex progress_mutex;
  sim::parallelFor(
      static_cast<int>(points.size()), args.jobs,
      [&](int i) { results[i] = evaluateMetric(points[i]); },
      [&](int done, int) {
        std::lock_guard lock(progress_mutex);
        progress.update(done);
      });
  progress.finish();

  std::vector<std::string> header = {sweep.parameter};
  for (const std::string& c : metricColumns(base)) header.push_back(c);
  CsvWriter out(args.csv, header);
  for (size_t i = 0; i < points.size(); ++i) {
    std::vector<double> row = {sweep.values[i]};
    row.insert(row.end(), results[i].begin(), results[i].end());
    out.row(row);
  }
  out.commit();
  return kOk;
}

}  // namespace ambient::app
