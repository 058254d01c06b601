// `ambient cluster render|sweep SCENE --tasks N --out DIR [-o OUT] [--submit]`: a Slurm array
// job whose task K renders the K-th frame range of the scene into DIR/part_K.mp4 (render) or
// runs the K-th shard of its sweep into DIR/part_K.csv (sweep), and a job that runs after every
// task succeeded (--dependency=afterok) and joins them (concat, merge). Slurm does the
// scheduling; this writes the two scripts and, with --submit, hands them to sbatch.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/cluster_cli.h"
#include "app/errors.h"
#include "app/progress.h"
#include "scene/load_scene.h"
#include "study/timeline.h"

namespace ambient::app {
namespace fs = std::filesystem;
namespace {

// a word for bash, quoted so that any path or --set value stays one word
std::string shellWord(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// this very binary, so the jobs run the same ambient (the nodes must see the same path)
std::string selfPath() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw UsageError("cluster: cannot find the ambient binary's path (/proc/self/exe)");
  return p.string();
}

std::string absolute(const std::string& p) { return fs::absolute(p).lexically_normal().string(); }

// the #SBATCH lines both scripts share
std::string header(const ClusterArgs& a, const std::string& name, const std::string& log) {
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# written by `ambient cluster " << a.what << "` (docs/cluster.md); add #SBATCH lines of your own below\n"
    << "#SBATCH --job-name=" << name << "\n"
    << "#SBATCH --output=" << log << "\n"
    << "#SBATCH --cpus-per-task=" << a.cpus_per_task << "\n";
  if (!a.partition.empty()) s << "#SBATCH --partition=" << a.partition << "\n";
  if (!a.time.empty()) s << "#SBATCH --time=" << a.time << "\n";
  return s.str();
}

void writeScript(const fs::path& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
  if (!f) throw OutputError("cannot write '" + path.string() + "'");
  f.close();
  fs::permissions(path, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
}

// `sbatch --parsable ARGS`: the job id it prints; UsageError when sbatch is missing or refuses
std::string sbatch(const std::string& args) {
  const std::string cmd = "sbatch --parsable " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) throw UsageError("cluster: cannot run sbatch");
  std::string out;
  char buf[256];
  while (std::fgets(buf, sizeof buf, p) != nullptr) out += buf;
  const int status = pclose(p);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  if (status != 0) {
    if (WIFEXITED(status) && WEXITSTATUS(status) == 127)
      throw UsageError("cluster --submit: sbatch is not installed here (is this a Slurm login node?); "
                       "without --submit the scripts are only written");
    throw UsageError("cluster --submit: sbatch refused the job: " + out);
  }
  return out.substr(0, out.find(';'));  // "ID" or "ID;cluster"
}

// " 'DIR/part_0000EXT' 'DIR/part_0001EXT' …"
std::string partList(const fs::path& dir, int tasks, const char* ext) {
  std::string parts;
  for (int k = 0; k < tasks; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "part_%04d%s", k, ext);
    parts += " " + shellWord((dir / name).string());
  }
  return parts;
}

}  // namespace

CLI::App* addCluster(CLI::App& app, ClusterArgs& a) {
  auto* c = app.add_subcommand("cluster", "Split a long video over a Slurm cluster: an array job of frame ranges, then one that joins them");
  c->add_option("what", a.what, "render (a video in frame ranges) or sweep (the [sweep] in shards)")
      ->required()
      ->check(CLI::IsMember({"render", "sweep"}));
  c->add_option("scene", a.scene, "Scene file (.toml)")->required();
  c->add_option("--set", a.sets, "Override a scene key, as for render")->take_all()->allow_extra_args(false);
  c->add_option("--tasks", a.tasks, "Array tasks: the frame ranges the video is split into")->required()->check(CLI::Range(1, 10000));
  c->add_option("--out", a.out, "Directory of the job scripts, the parts and the logs")->required();
  c->add_option("-o,--output", a.output, "The joined video (.mp4) or table (.csv) (default: DIR/video.mp4, DIR/sweep.csv)");
  c->add_option("--partition", a.partition, "#SBATCH --partition (default: the cluster's)");
  c->add_option("--time", a.time, "#SBATCH --time of each task, e.g. 30:00 (default: the partition's)");
  c->add_option("--cpus-per-task", a.cpus_per_task, "#SBATCH --cpus-per-task (default 2)")->check(CLI::Range(1, 1024));
  c->add_flag("--submit", a.submit, "Submit both jobs with sbatch (else only write the scripts)");
  c->add_flag("-q,--quiet", a.quiet, "No notes");
  return c;
}

namespace {

// what the two scripts run: the array task's command, and the join of the parts
struct Plan {
  std::string task_lines;   // bash after the #SBATCH lines of the array script
  std::string join_line;    // the join script's command
  std::string output;       // the joined file
  std::string what_tasks;   // "3 tasks of about 30 of 91 frames"
};

// render: task K renders frames [K·F/N, (K+1)·F/N) into part_K.mp4; each part simulates from
// t = 0, so its frames are those of a one-machine render
Plan renderPlan(const ClusterArgs& a, const scene::SceneSpec& spec, const fs::path& dir, const std::string& run) {
  const int frames = study::Timeline::of(spec).frames;
  if (a.tasks > frames)
    throw UsageError("--tasks " + std::to_string(a.tasks) + ": the video has only " + std::to_string(frames) + " frames");
  Plan plan;
  plan.output = absolute(a.output.empty() ? (dir / "video.mp4").string() : a.output);
  if (plan.output.size() < 5 || plan.output.compare(plan.output.size() - 4, 4, ".mp4") != 0)
    throw UsageError("cluster render joins MP4 parts: -o must end in .mp4 (got '" + a.output + "')");
  std::ostringstream t;
  t << "ranges=(";
  for (int k = 0; k < a.tasks; ++k)
    t << (k ? " " : "") << static_cast<long>(frames) * k / a.tasks << ":" << static_cast<long>(frames) * (k + 1) / a.tasks;
  t << ")\ntask=${SLURM_ARRAY_TASK_ID:?run me with sbatch}\n"
    << "exec " << run << " --frames \"${ranges[$task]}\" -o \"" << dir.string()
    << "/part_$(printf %04d \"$task\").mp4\" -q\n";
  plan.task_lines = t.str();
  plan.join_line = "concat" + partList(dir, a.tasks, ".mp4") + " -o " + shellWord(plan.output);
  plan.what_tasks = std::to_string(a.tasks) + " tasks of about " + std::to_string(frames / a.tasks) + " of " +
                    std::to_string(frames) + " frames";
  return plan;
}

// sweep: task K runs shard K+1 of N (sweep_parts.h) into part_K.csv, resuming from part_K.csv.resume when Slurm requeues it
Plan sweepPlan(const ClusterArgs& a, const scene::SceneSpec& spec, const fs::path& dir, const std::string& run) {
  if (!spec.sweep.present) throw UsageError(a.scene + " has no [sweep] section");
  const int points = static_cast<int>(spec.sweep.values.size());
  if (a.tasks > points)
    throw UsageError("--tasks " + std::to_string(a.tasks) + ": the sweep has only " + std::to_string(points) + " points");
  Plan plan;
  plan.output = absolute(a.output.empty() ? (dir / "sweep.csv").string() : a.output);
  // the shard is named in the script, not taken from the running array: a task re-run alone
  // (sbatch --array=K) is still shard K+1 of N
  plan.task_lines = "task=${SLURM_ARRAY_TASK_ID:?run me with sbatch}\nexec " + run + " --shard \"$((task + 1))/" +
                    std::to_string(a.tasks) + "\" --csv \"" + dir.string() + "/part_$(printf %04d \"$task\").csv\" -q\n";
  plan.join_line = "merge" + partList(dir, a.tasks, ".csv") + " --csv " + shellWord(plan.output);
  plan.what_tasks = std::to_string(a.tasks) + " shards of about " + std::to_string(points / a.tasks) + " of " +
                    std::to_string(points) + " points";
  return plan;
}

}  // namespace

int runCluster(const ClusterArgs& a) {
  // the scene as the tasks will read it
  const scene::SceneDocument doc(a.scene, a.what == "render" ? scene::SpecUse::Frames : scene::SpecUse::Data);
  const scene::SceneSpec spec = doc.spec(a.sets);
  const fs::path dir = absolute(a.out);
  fs::create_directories(dir / "logs");
  // the command every task runs: this binary, the subcommand, the scene and its overrides,
  // each quoted (the plan adds the part's options)
  const std::string binary = shellWord(selfPath());
  std::string run = binary + " " + a.what + " " + shellWord(absolute(a.scene));
  for (const std::string& s : a.sets) run += " --set " + shellWord(s);
  const Plan plan = a.what == "render" ? renderPlan(a, spec, dir, run) : sweepPlan(a, spec, dir, run);

  const std::string name = a.what == "render" ? "ambient-render" : "ambient-sweep";
  const std::string join = a.what == "render" ? "ambient-concat" : "ambient-merge";
  writeScript(dir / "tasks.sbatch", header(a, name, (dir / "logs" / "task_%a.log").string()) + "#SBATCH --array=0-" +
                                        std::to_string(a.tasks - 1) + "\n#SBATCH --requeue\nset -euo pipefail\n" +
                                        plan.task_lines);
  writeScript(dir / "join.sbatch", header(a, join, (dir / "logs" / "join.log").string()) + "set -euo pipefail\nexec " +
                                       binary + " " + plan.join_line + "\n");
  note(a.quiet, "wrote " + (dir / "tasks.sbatch").string() + " (" + plan.what_tasks + ") and " +
                    (dir / "join.sbatch").string());
  if (!a.submit) {
    std::printf("submit with:\n  id=$(sbatch --parsable %s)\n  sbatch --dependency=afterok:$id %s\n",
                (dir / "tasks.sbatch").c_str(), (dir / "join.sbatch").c_str());
    return kOk;
  }
  const std::string tasks_id = sbatch(shellWord((dir / "tasks.sbatch").string()));
  const std::string join_id = sbatch("--dependency=afterok:" + tasks_id + " " + shellWord((dir / "join.sbatch").string()));
  std::printf("%s: job %s (%d array tasks)\n%s: job %s (after every task succeeded) -> %s\n"
              "follow with: squeue -j %s,%s   logs: %s/logs/\n",
              a.what.c_str(), tasks_id.c_str(), a.tasks, a.what == "render" ? "concat" : "merge", join_id.c_str(),
              plan.output.c_str(), tasks_id.c_str(), join_id.c_str(), dir.c_str());
  return kOk;
}

}  // namespace ambient::app
