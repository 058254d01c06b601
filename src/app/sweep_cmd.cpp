// `ambient sweep`: the [sweep] metric at every parameter value, in parallel. Each point is an
// independent run built from the same document, so results do not depend on --jobs, nor on how
// the points are split into shards (sweep_parts.h) and merged again.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>

#include "app/commands.h"
#include "app/errors.h"
#include "app/progress.h"
#include "app/sweep_parts.h"
#include "scene/load_scene.h"
#include "sim/parallel.h"
#include "sim/stop.h"
#include "study/csv_writer.h"
#include "study/metric.h"

namespace ambient::app {
using namespace ambient::study;
namespace {

// the cells of point i's row, as `ambient sweep` writes them
std::string rowText(double value, const std::vector<double>& result) {
  std::string text = formatNumber(value);
  for (double v : result) text += "," + formatNumber(v);
  return text;
}

// identical results at every value: the parameter does not act on this scene (e.g.
// platform.omega with drive = "free"); say so rather than hand back a flat table
void warnIfFlat(const scene::SweepSpec& sweep, const std::vector<std::vector<double>>& results) {
  bool flat = results.size() > 1;
  for (size_t i = 1; i < results.size() && flat; ++i) flat = results[i] == results[0];
  if (flat)
    note(false, "warning: every value of " + sweep.parameter + " gives the same result: " + sweep.parameter +
                    " has no effect on this scene as it is set up (check the keys it depends on, e.g. "
                    "platform.omega needs a driven platform)");
}

// the metric at `indices` of `points`, in parallel; `done(i, result)` after each (any thread)
void runPoints(const std::vector<scene::SceneSpec>& points, const std::vector<int>& indices, int jobs, bool quiet,
               const std::function<void(int, const std::vector<double>&)>& done) {
  Progress progress("sweep", static_cast<long>(indices.size()), quiet);
  std::mutex mutex;
  sim::parallelFor(
      static_cast<int>(indices.size()), jobs,
      [&](int k) {
        const std::vector<double> r = evaluateMetric(points[indices[k]]);
        std::lock_guard lock(mutex);
        done(indices[k], r);
      },
      [&](int n, int) {
        std::lock_guard lock(mutex);
        progress.update(n);
      });
  progress.finish();
}

// One shard: its points, each completed row appended at once to PART.resume (so a killed or
// pre-empted task resumes from there when run again), then the part written and the journal
// removed.
int runShard(const SweepArgs& args, const Shard& shard, const std::vector<scene::SceneSpec>& points,
             const std::vector<std::string>& header) {
  const scene::SweepSpec& sweep = points.empty() ? scene::SweepSpec{} : points.front().sweep;
  const int total = static_cast<int>(points.size());
  const std::string line = partLine(sceneHash(args.scene, args.sets), total, shard);
  const std::string journal = args.csv + ".resume";
  std::map<int, std::string> rows;
  for (auto& [i, text] : readJournal(journal, line, header.size())) rows[i] = text;
  if (!rows.empty()) note(args.quiet, "resuming: " + std::to_string(rows.size()) + " points done in " + journal);
  std::vector<int> todo;
  for (int i : shard.points(total))
    if (!rows.count(i)) todo.push_back(i);

  // the journal: its origin line, the rows kept, then each new row as it completes
  std::FILE* j = std::fopen(journal.c_str(), "w");
  if (j == nullptr) throw OutputError("cannot write " + journal);
  std::fprintf(j, "%s\n", line.c_str());
  for (const auto& [i, text] : rows) std::fprintf(j, "%d,%s\n", i, text.c_str());
  std::fflush(j);
  try {
    runPoints(points, todo, args.jobs, args.quiet, [&](int i, const std::vector<double>& r) {
      rows[i] = rowText(sweep.values[i], r);
      std::fprintf(j, "%d,%s\n", i, rows[i].c_str());
      std::fflush(j);
    });
  } catch (const sim::Stopped&) {
    std::fclose(j);
    note(false, "interrupted: " + std::to_string(rows.size()) + " of this shard's " +
                    std::to_string(shard.points(total).size()) + " points are kept in " + journal +
                    "; run the same command again to finish the rest");
    throw;
  }
  std::fclose(j);

  std::vector<std::string> part_header = {"point"};
  part_header.insert(part_header.end(), header.begin(), header.end());
  CsvWriter out(args.csv, part_header, line + "\n");
  for (const auto& [i, text] : rows) out.rowText({std::to_string(i), text});
  out.commit();
  std::filesystem::remove(journal);
  return kOk;
}

}  // namespace

int runSweep(const SweepArgs& args) {
  const scene::SceneDocument doc(args.scene);
  const scene::SceneSpec base = doc.spec(args.sets);
  if (!base.sweep.present) throw UsageError(args.scene + " has no [sweep] section");
  if (args.csv.empty()) throw UsageError("sweep needs --csv PATH");
  const scene::SweepSpec& sweep = base.sweep;
  const std::optional<Shard> shard = args.shard.empty() ? shardFromSlurm() : parseShard(args.shard);

  // build (and so validate) every point before any work starts
  std::vector<scene::SceneSpec> points;
  for (double v : sweep.values) points.push_back(sweepPointSpec(doc, args.sets, sweep, v));
  std::vector<std::string> header = {sweep.parameter};
  for (const std::string& c : metricColumns(base)) header.push_back(c);
  if (shard) return runShard(args, *shard, points, header);

  // one machine: every point, then the table in point order
  std::vector<int> all(points.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  std::vector<std::vector<double>> results(points.size());
  runPoints(points, all, args.jobs, args.quiet, [&](int i, const std::vector<double>& r) { results[i] = r; });
  warnIfFlat(sweep, results);
  CsvWriter out(args.csv, header);
  for (size_t i = 0; i < points.size(); ++i) out.rowText({rowText(sweep.values[i], results[i])});
  out.commit();
  return kOk;
}

}  // namespace ambient::app
