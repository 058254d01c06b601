// `ambient bench soak`: a long video, its memory and frame rate over time (soak_bench.h).
#include "bench/soak_bench.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "scene/load_scene.h"
#include "sim/stop.h"
#include "study/animation.h"
#include "pipeline/pipeline.h"
#include "study/timeline.h"

namespace ambient::bench {
namespace {

using Clock = std::chrono::steady_clock;

// a "VmRSS:" / "VmHWM:" line of /proc/self/status, in MiB
double statusMiB(const std::string& key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key, 0) == 0) return std::stod(line.substr(key.size())) / 1024.0;  // kB → MiB
  return -1;
}

// the scene stretched to video_s seconds of simulated time and video, at the benchmark's size
std::vector<std::string> soakOverrides(const SoakOptions& o) {
  const std::string s = std::to_string(o.video_s);
  return {"simulate.t_end=" + s, "render.duration=" + s, "render.width=" + std::to_string(o.width),
          "render.height=" + std::to_string(o.height)};
}

// prints one row of the table: the state after `frames` frames
class SoakReport {
 public:
  SoakReport() : start_(Clock::now()), last_(start_) {
    std::printf("%8s %9s %12s %9s %10s\n", "frames", "wall s", "fps (last)", "RSS MiB", "peak MiB");
  }
  void row(long frames) {
    const auto now = Clock::now();
    const double wall = std::chrono::duration<double>(now - start_).count();
    const double dt = std::chrono::duration<double>(now - last_).count();
    const double fps = dt > 0 ? (frames - last_frames_) / dt : 0;
    std::printf("%8ld %9.1f %12.1f %9.1f %10.1f\n", frames, wall, fps, statusMiB("VmRSS:"),
                statusMiB("VmHWM:"));
    std::fflush(stdout);
    last_ = now;
    last_frames_ = frames;
  }
  double wallSeconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

 private:
  Clock::time_point start_, last_;
  long last_frames_ = 0;
};

}  // namespace

bool benchSoak(const SoakOptions& o) {
  const scene::SceneSpec spec = scene::loadScene(o.scene, soakOverrides(o), scene::SpecUse::Frames);
  const study::Timeline tl = study::Timeline::of(spec);
  std::printf("soak: %s, %g s of video at %dx%d, %g fps: %d frames\n", o.scene.c_str(), o.video_s,
              spec.render.width, spec.render.height, spec.render.fps, tl.frames);

  // the video goes to a temporary file that is removed whatever happens
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / ("ambient-soak-" + std::to_string(getpid()) + ".mp4");
  struct Remove {
    std::filesystem::path p;
    ~Remove() { std::filesystem::remove(p); }
  } remove{out};

  SoakReport report;
  auto anim = study::makeAnimation(spec, tl, spec.render.width, spec.render.height);
  anim->prepare(tl.t_end);
  report.row(0);  // after preparing: the run's history is in memory

  pipeline::PipelineJob job;
  job.output = pipeline::FrameOutput::Video;
  job.path = out.string();
  job.first = 0;
  job.last = tl.frames;
  job.frameAt = [&](int i) { return anim->frameAt(tl.frameTime(i)); };
  pipeline::PipelineHooks hooks;
  hooks.stop = [] { return sim::stopRequested(); };
  hooks.progress = [&](long written) {
    if (written % o.report_every == 0) report.row(written);
  };
  const pipeline::PipelineResult r = pipeline::runPipeline(spec.render, job, hooks);
  report.row(r.written);
  std::printf("soak: %d frames in %.1f s (%.1f fps)%s, MP4 of %.1f MiB\n", r.written, report.wallSeconds(),
              r.written / report.wallSeconds(), r.stopped ? ", stopped early" : "",
              std::filesystem::exists(out) ? std::filesystem::file_size(out) / 1048576.0 : 0.0);
  return r.stopped;
}

}  // namespace ambient::bench
