// `ambient merge PARTS… --csv all.csv [--partial]`: the parts of a sharded sweep joined into the
// table `ambient sweep` writes on one machine, byte for byte (sweep_parts.h).
#include <filesystem>
#include <map>
#include <set>

#include "app/cluster_cli.h"
#include "app/errors.h"
#include "app/progress.h"
#include "app/sweep_parts.h"
#include "study/csv_writer.h"

namespace ambient::app {
namespace {

// "3, 7, 11" (at most 20, then "… and N more")
std::string listOf(const std::vector<int>& points) {
  std::string s;
  for (size_t k = 0; k < points.size() && k < 20; ++k) s += (k ? ", " : "") + std::to_string(points[k]);
  if (points.size() > 20) s += " … and " + std::to_string(points.size() - 20) + " more";
  return s;
}

}  // namespace

CLI::App* addMerge(CLI::App& app, MergeArgs& a) {
  auto* c = app.add_subcommand("merge", "Join the parts of a sharded sweep (ambient sweep --shard K/N) into one CSV");
  c->add_option("parts", a.parts, "The parts (CSV files of ambient sweep --shard)")->required();
  c->add_option("--csv", a.csv, "The joined table, as ambient sweep writes it on one machine")->required();
  c->add_flag("--partial", a.partial, "Write the points there are, naming the missing ones, instead of failing");
  c->add_flag("-q,--quiet", a.quiet, "No notes");
  return c;
}

int runMerge(const MergeArgs& a) {
  // every part of the same scene, overrides and sweep, with the same columns; a part that does
  // not exist (its task never finished) only loses its points, which are named below
  std::vector<Part> parts;
  for (const std::string& p : a.parts) {
    if (!std::filesystem::exists(p)) {
      note(a.quiet, "merge: " + p + " does not exist (its shard did not finish)");
      continue;
    }
    parts.push_back(readPart(p));
  }
  if (parts.empty()) throw UsageError("merge: none of the " + std::to_string(a.parts.size()) + " parts exists");
  const Part& first = parts.front();
  for (const Part& p : parts)
    if (p.hash != first.hash || p.points != first.points || p.header != first.header)
      throw UsageError("merge: " + p.path + " is a part of another sweep than " + first.path +
                       " (its scene, --set options or [sweep] differ: scene " + p.hash + " of " +
                       std::to_string(p.points) + " points, against " + first.hash + " of " +
                       std::to_string(first.points) + ")");

  // each point exactly once
  std::map<int, const std::string*> rows;
  std::set<int> duplicated;
  for (const Part& p : parts)
    for (const auto& [i, text] : p.rows)
      if (!rows.emplace(i, &text).second) duplicated.insert(i);
  std::vector<int> missing;
  for (int i = 0; i < first.points; ++i)
    if (!rows.count(i)) missing.push_back(i);
  if (!duplicated.empty())
    throw UsageError("merge: " + std::string(duplicated.size() == 1 ? "point " : "points ") +
                     listOf({duplicated.begin(), duplicated.end()}) + (duplicated.size() == 1 ? " is" : " are") +
                     " in more than one part (merge each shard's part once)");
  if (!missing.empty() && !a.partial)
    throw UsageError("merge: " + std::to_string(missing.size()) + " of " + std::to_string(first.points) +
                     " points are missing: " + listOf(missing) +
                     " (run their shards again, or merge --partial to write the points there are)");
  if (!missing.empty())
    note(a.quiet, "partial: " + std::to_string(missing.size()) + " of " + std::to_string(first.points) +
                      " points are missing and left out: " + listOf(missing));

  study::CsvWriter out(a.csv, first.header);
  for (const auto& [i, text] : rows) out.rowText({*text});
  out.commit();
  return kOk;
}

}  // namespace ambient::app
