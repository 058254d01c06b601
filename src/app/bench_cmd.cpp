// `ambient bench`: the benchmarks of src/bench with this process set up as a render is, and
// this CLI's own render as the end-to-end run.
#include <malloc.h>

#include <cstdio>
#include <filesystem>

#include "app/commands.h"
#include "app/errors.h"
#include "app/signals.h"
#include "bench/soak_bench.h"
#include "bench/view/session_bench.h"
#include "bench/serve_bench.h"

namespace ambient::app {

std::string defaultScenePath() {
  // relative to the binary: installed beside it, or the build directory of a checkout
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe");
  for (const auto& dir : {exe.parent_path(), exe.parent_path().parent_path()}) {
    const std::filesystem::path scene = dir / "scenes" / "beanie_passive.toml";
    if (std::filesystem::exists(scene)) return scene.string();
  }
  throw UsageError("no scenes/beanie_passive.toml beside " + exe.string() +
                   " or one folder above it: give the scene with --scene");
}

namespace {

// the interactive session at 1280x720 with every panel open (bench/view/session_bench.h), on the
// default scene and on fig5_4 beside it
void benchView() {
  const std::filesystem::path scenes = std::filesystem::path(defaultScenePath()).parent_path();
  struct Case {
    const char *scene, *key, *a, *b;
    int edits;
  };
  for (const Case& c : {Case{"beanie_passive.toml", "beanie.1.phi", "1.0", "0.9", 41},
                        Case{"fig5_4_impact_flow.toml", "neighbour.impact_angle", "0.0", "0.05", 9}}) {
    for (double at : {0.0, 10.0}) {
      const viewer::ViewBenchResult r =
          viewer::benchmarkView((scenes / c.scene).string(), 1280, 720, 300, c.key, c.a, c.b, c.edits, at);
      std::printf("view: %-24s 1280x720, panels open: %5.1f frames/s (median %.1f ms, CPU %.1f ms a frame, %.1f ms with the panels hidden); "
                  "%d edits of %s at t = %g s to their first frame: median %.0f ms, p95 %.0f ms, max %.0f ms\n",
                  c.scene, r.fps, r.frame_ms_median, r.cpu_ms_per_frame, r.cpu_ms_per_frame_hidden, c.edits, c.key, at, r.edit_ms_median,
                  r.edit_ms_p95, r.edit_ms_max);
      std::fflush(stdout);
    }
  }
}

// `ambient serve` at 1280x720 to a WebSocket client in this process, on the default scene,
// once per codec
void benchServe() {
  const std::string scene = defaultScenePath();
  for (const web::Codec codec : {web::Codec::Jpeg, web::Codec::H264}) {
    const web::ServeBenchResult r = web::benchmarkServe(scene, 1280, 720, 10, 40, codec);
    std::printf("serve: beanie_passive.toml 1280x720, %s, local client: %5.1f frames/s delivered (%.1f kB a frame%s); "
                "input to its frame: median %.0f ms, p95 %.0f ms (%d inputs); load average %.2f before\n",
                codec == web::Codec::H264 ? "H.264 crf 23 superfast" : "JPEG q85", r.fps, r.kbytes_per_frame,
                codec == web::Codec::H264 ? (", " + std::to_string(r.key_frames) + " IDRs").c_str() : "",
                r.latency_ms_median, r.latency_ms_p95, r.latency_samples, r.load_before);
    std::fflush(stdout);
  }
}

}  // namespace

int runBench(const BenchArgs& a) {
  if (a.what == BenchWhat::View) {
    benchView();
    return kOk;
  }
  if (a.what == BenchWhat::Serve) {
    benchServe();
    return kOk;
  }
  if (a.what == BenchWhat::Soak) {
    const bool stopped = bench::benchSoak({a.scene.empty() ? defaultScenePath() : a.scene, a.video_s, a.width, a.height});
    return stopped ? 128 + stopSignal() : kOk;
  }
  const auto wants = [&](BenchWhat w) { return a.what == BenchWhat::All || a.what == w; };
  bench::BenchOptions o = a;
  if (o.scene.empty() && (wants(BenchWhat::Render) || wants(BenchWhat::Still)))
    o.scene = defaultScenePath();
  if (wants(BenchWhat::Render)) {
    // `ambient render` draws on the main thread, whose heap is on huge pages (allocator.h); the
    // timed renders run on a worker thread, which would get an arena of its own without them.
    // One arena for every thread keeps the end-to-end runs and x264 alone (main thread) under
    // the conditions of a real render. Set before this benchmark starts any thread.
    mallopt(M_ARENA_MAX, 1);
    bench::benchRender(o, [](const std::string& scene, const std::vector<std::string>& sets,
                             const std::string& output, int frames) {
      RenderArgs r;
      r.scene = scene;
      r.sets = sets;
      r.output = output;
      r.frames = "0:" + std::to_string(frames);
      r.quiet = true;
      runRender(r);
    });
  }
  if (wants(BenchWhat::Still)) bench::benchStill(o, std::filesystem::read_symlink("/proc/self/exe").string());
  if (wants(BenchWhat::Sweep)) bench::benchSweep();
  if (wants(BenchWhat::Vortex)) bench::benchVortex();
  return kOk;
}

}  // namespace ambient::app
