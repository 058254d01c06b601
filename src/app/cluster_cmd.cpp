// `ambient cluster render SCENE --tasks N --out DIR -o video.mp4 [--submit]`: a Slurm array
// job whose task K renders the K-th frame range of the scene into DIR/part_K.mp4, and a concat
// job that runs after every task succeeded (--dependency=afterok) and joins them. Slurm does the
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
std::string quoted(const std::string& s) {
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

}  // namespace

CLI::App* addCluster(CLI::App& app, ClusterArgs& a) {
  auto* c = app.add_subcommand("cluster", "Split a long video over a Slurm cluster: an array job of frame ranges, then one that joins them");
  c->add_option("what", a.what, "render (a video in frame ranges)")->required()->check(CLI::IsMember({"render"}));
  c->add_option("scene", a.scene, "Scene file (.toml)")->required();
  c->add_option("--set", a.sets, "Override a scene key, as for render")->take_all()->allow_extra_args(false);
  c->add_option("--tasks", a.tasks, "Array tasks: the frame ranges the video is split into")->required()->check(CLI::Range(1, 10000));
  c->add_option("--out", a.out, "Directory of the job scripts, the parts and the logs")->required();
  c->add_option("-o,--output", a.output, "The joined video (.mp4)")->required();
  c->add_option("--partition", a.partition, "#SBATCH --partition (default: the cluster's)");
  c->add_option("--time", a.time, "#SBATCH --time of each task, e.g. 30:00 (default: the partition's)");
  c->add_option("--cpus-per-task", a.cpus_per_task, "#SBATCH --cpus-per-task (default 2)")->check(CLI::Range(1, 1024));
  c->add_flag("--submit", a.submit, "Submit both jobs with sbatch (else only write the scripts)");
  c->add_flag("-q,--quiet", a.quiet, "No notes");
  return c;
}

int runCluster(const ClusterArgs& a) {
  if (a.output.size() < 5 || a.output.compare(a.output.size() - 4, 4, ".mp4") != 0)
    throw UsageError("cluster render joins MP4 parts: -o must end in .mp4 (got '" + a.output + "')");
  // the scene as the tasks will read it: the frame count decides the ranges
  const scene::SceneDocument doc(a.scene, scene::SpecUse::Frames);
  const scene::SceneSpec spec = doc.spec(a.sets);
  const int frames = study::Timeline::of(spec).frames;
  if (a.tasks > frames)
    throw UsageError("--tasks " + std::to_string(a.tasks) + ": the video has only " + std::to_string(frames) + " frames");

  const fs::path dir = absolute(a.out);
  fs::create_directories(dir / "logs");
  const std::string ambient = quoted(selfPath());
  std::string sets;
  for (const std::string& s : a.sets) sets += " --set " + quoted(s);

  // task K renders frames [K·F/N, (K+1)·F/N) into part_K.mp4; each part simulates from t = 0,
  // so its frames are those of a one-machine render
  std::ostringstream render;
  render << header(a, "ambient-render", (dir / "logs" / "render_%a.log").string()) << "#SBATCH --array=0-"
         << a.tasks - 1 << "\n#SBATCH --requeue\nset -euo pipefail\nranges=(";
  std::string parts;
  for (int k = 0; k < a.tasks; ++k) {
    const long first = static_cast<long>(frames) * k / a.tasks, last = static_cast<long>(frames) * (k + 1) / a.tasks;
    render << (k ? " " : "") << first << ":" << last;
    char name[32];
    std::snprintf(name, sizeof name, "part_%04d.mp4", k);
    parts += " " + quoted((dir / name).string());
  }
  render << ")\ntask=${SLURM_ARRAY_TASK_ID:?run me with sbatch}\n"
         << "exec " << ambient << " render " << quoted(absolute(a.scene)) << sets
         << " --frames \"${ranges[$task]}\" -o \"" << dir.string() << "/part_$(printf %04d \"$task\").mp4\" -q\n";
  std::ostringstream concat;
  concat << header(a, "ambient-concat", (dir / "logs" / "concat.log").string()) << "set -euo pipefail\n"
         << "exec " << ambient << " concat" << parts << " -o " << quoted(absolute(a.output)) << "\n";
  writeScript(dir / "render.sbatch", render.str());
  writeScript(dir / "concat.sbatch", concat.str());
  note(a.quiet, "wrote " + (dir / "render.sbatch").string() + " (" + std::to_string(a.tasks) + " tasks of about " +
                    std::to_string(frames / a.tasks) + " of " + std::to_string(frames) + " frames) and " +
                    (dir / "concat.sbatch").string());
  if (!a.submit) {
    std::printf("submit with:\n  id=$(sbatch --parsable %s)\n  sbatch --dependency=afterok:$id %s\n",
                (dir / "render.sbatch").c_str(), (dir / "concat.sbatch").c_str());
    return kOk;
  }
  const std::string render_id = sbatch(quoted((dir / "render.sbatch").string()));
  const std::string concat_id = sbatch("--dependency=afterok:" + render_id + " " + quoted((dir / "concat.sbatch").string()));
  std::printf("render: job %s (%d array tasks)\nconcat: job %s (after every task succeeded) -> %s\n"
              "follow with: squeue -j %s,%s   logs: %s/logs/\n",
              render_id.c_str(), a.tasks, concat_id.c_str(), absolute(a.output).c_str(), render_id.c_str(),
              concat_id.c_str(), dir.c_str());
  return kOk;
}

}  // namespace ambient::app
