#pragma once
// `ambient concat` and `ambient cluster`: a long video rendered in frame ranges, on one machine
// or as a Slurm array job, and joined into one MP4 (docs/cluster.md). Their options, and the
// commands.
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "app/commands.h"

namespace ambient::app {

struct ConcatArgs {
  std::vector<std::string> parts;  // MP4 parts, in order
  std::string output;              // the joined .mp4
  bool quiet = false;
};
CLI::App* addConcat(CLI::App& app, ConcatArgs& args);
int runConcat(const ConcatArgs& args);

struct MergeArgs {
  std::vector<std::string> parts;  // CSV parts of `ambient sweep --shard`
  std::string csv;                 // the joined table
  bool partial = false;            // write what there is instead of failing on missing points
  bool quiet = false;
};
CLI::App* addMerge(CLI::App& app, MergeArgs& args);
int runMerge(const MergeArgs& args);

struct ClusterArgs : SceneArgs {
  std::string what;            // "render"
  int tasks = 0;               // array tasks (frame ranges)
  std::string out;             // directory of the scripts, parts and logs
  std::string output;          // render: the joined video (.mp4)
  std::string partition, time; // #SBATCH --partition, --time (empty: the cluster's defaults)
  int cpus_per_task = 2;       // #SBATCH --cpus-per-task
  bool submit = false;         // sbatch both jobs; else only write the scripts
};
CLI::App* addCluster(CLI::App& app, ClusterArgs& args);
int runCluster(const ClusterArgs& args);

}  // namespace ambient::app
