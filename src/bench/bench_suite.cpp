// The benchmarks behind `ambient bench`: timings, printed (benchmarks are never part of the tests).
//   render  300 frames of the default scene at 1920×1080, 30 fps: ms per stage, end-to-end fps,
//           beside libx264 alone at the same preset and crf
//   still   a 1080p PNG still, process start to exit
//   sweep   the 71-point frequency sweep at T = 400, rtol 1e-10
//   vortex  velocity evaluation ns/N², the 50-ejection PD run, a 1080p frame with 60×34 arrows
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>
#include <vector>

#include "bench/bench_suite.h"
#include "output/mp4_sink.h"
#include "bench/x264_bench.h"
#include "output/yuv_convert.h"
#include "bench/render_bench.h"
#include "render/offscreen_renderer.h"
#include "scene/load_scene.h"
#include "bench/beanie_bench.h"
#include "bench/vortex_bench.h"
#include "sim/vortex_system.h"
#include "study/animation.h"
#include "study/errors.h"
#include "pipeline/pipeline.h"
#include "study/system.h"
#include "systems/vortex/vortex_view.h"

extern char** environ;

namespace ambient::bench {
using namespace ambient::study;
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

std::vector<std::string> sizeOverrides(const BenchOptions& a) {
  return {"render.width=" + std::to_string(a.width), "render.height=" + std::to_string(a.height),
          "render.fps=30", "render.preset=\"" + a.preset + "\"", "render.crf=" + std::to_string(a.crf)};
}

// per-stage costs measured one stage at a time, on this thread; every rendered frame is also
// kept (as yuv420p) for the x264-alone run
void benchStages(const BenchOptions& a, const scene::SceneSpec& spec, output::X264Bench& alone) {
  const Timeline tl = Timeline::of(spec);
  const int n = std::min(a.frames, tl.frames);
  // simulate alone: the same sample grid the animation walks
  auto t0 = Clock::now();
  simulateFrames(spec, tl, n);
  const double sim_ms = msSince(t0) / n;
  // simulate + build frames
  auto anim = makeAnimation(spec, tl, spec.render.width, spec.render.height);
  anim->prepare(tl.t_end);
  std::vector<viz::Frame> frames;
  t0 = Clock::now();
  for (int i = 0; i < n; ++i) frames.push_back(anim->frameAt(tl.frameTime(i)));
  const double build_ms = msSince(t0) / n - sim_ms;
  // draw and read back
  // as a video render: rasterize on this thread
  render::OffscreenRenderer renderer({spec.render.width, spec.render.height, spec.render.msaa, true, 0});
  image::Image img;
  double draw = 0, read = 0;
  std::vector<image::Image> images;
  for (int i = 0; i < n; ++i) {
    renderer.draw(frames[i], img);
    draw += renderer.lastDrawMs();
    read += renderer.lastReadbackMs();
    alone.add(img);
    if (i % 10 == 0) images.push_back(img);
  }
  // draw + read back + convert of a video frame: the whole image then the whole conversion,
  // against bands of rows converted while they are in cache (as a video render does)
  const int w = spec.render.width, h = spec.render.height;
  std::vector<uint8_t> yuv(static_cast<size_t>(w) * h * 3 / 2);
  const output::YuvPlanes planes{yuv.data(), yuv.data() + w * h, yuv.data() + w * h * 5 / 4, w, w / 2, w / 2};
  t0 = Clock::now();
  for (int i = 0; i < n; ++i) {
    renderer.draw(frames[i], img);
    output::rgbaRowsToYuv420Bt709(img.rgba.data(), w, 0, h, planes);
  }
  const double whole_ms = msSince(t0) / n;
  t0 = Clock::now();
  for (int i = 0; i < n; ++i) {
    renderer.drawInBands(frames[i], pipeline::kVideoBandRows, [&](const uint8_t* rgba, int y0, int rows) {
      output::rgbaRowsToYuv420Bt709(rgba, w, y0, rows, planes);
    });
  }
  const double banded_ms = msSince(t0) / n;
  std::printf("  draw + read back + RGBA->yuv420p  %.2f ms/frame whole, %.2f in bands of %d rows\n",
              whole_ms, banded_ms, pipeline::kVideoBandRows);

  // encode (convert + x264) on the sink's thread
  const std::string tmp = (std::filesystem::temp_directory_path() / "ambient_bench_stage.mp4").string();
  output::Mp4Options o{spec.render.width, spec.render.height, 30, a.crf, a.preset};
  double encode_ms = 0;
  {
    output::Mp4Sink sink(tmp, o);
    for (int i = 0; i < n; ++i) sink.write(images[(i / 10) % images.size()], i);
    sink.finish();
    const output::Mp4Stats st = sink.stats();
    encode_ms = (st.convert_ms + st.encode_ms) / std::max<long>(1, st.frames);
    std::printf("  encode     %7.2f ms/frame  (RGBA->yuv420p %.2f, x264 %.2f)\n", encode_ms,
                st.convert_ms / st.frames, st.encode_ms / st.frames);
  }
  std::filesystem::remove(tmp);
  std::printf("  simulate   %7.2f ms/frame\n  build      %7.2f ms/frame\n", sim_ms, build_ms);
  std::printf("  draw       %7.2f ms/frame\n  read back  %7.2f ms/frame\n", draw / n, read / n);
}

struct TimedRun {
  double seconds = 0;      // wall, the whole runRender call
  double cpu_percent = 0;  // process CPU over that time (200 = two cores)
};

// one `ambient render` of the first `frames` frames into a temporary MP4, on a thread of its
// own: a video render lowers its thread's priority for good, and the next run's x264 threads
// must not inherit that
TimedRun timeRender(const BenchOptions& a, const RenderVideo& render, int frames) {
  const std::string output = (std::filesystem::temp_directory_path() / "ambient_bench.mp4").string();
  TimedRun run;
  std::exception_ptr error;
  std::thread worker([&] {
    try {
      const double cpu0 = output::processCpuSeconds();
      const auto t0 = Clock::now();
      render(a.scene, sizeOverrides(a), output, frames);
      run.seconds = msSince(t0) / 1000;
      run.cpu_percent = 100 * (output::processCpuSeconds() - cpu0) / run.seconds;
    } catch (...) {
      error = std::current_exception();
    }
  });
  worker.join();
  std::filesystem::remove(output);
  if (error) std::rethrow_exception(error);
  return run;
}

}  // namespace

long simulateFrames(const scene::SceneSpec& spec, const Timeline& tl, int frames) {
  // the scene's own system (a vortex scene runs the vortex model, not an empty beanie run)
  const auto run = systemOf(spec).run(spec);
  for (long k = 0; k <= static_cast<long>(frames - 1) * tl.substeps; ++k)
    advanceOrThrow(*run, tl.sampleTime(k), spec.path);
  return run->rhsEvaluations();
}

void benchRender(const BenchOptions& a, const RenderVideo& render) {
  const std::string scene = a.scene;
  const scene::SceneSpec spec = scene::loadScene(scene, sizeOverrides(a), scene::SpecUse::Frames);
  const int frames = std::min(a.frames, Timeline::of(spec).frames);
  std::printf("render: %s, %d frames at %dx%d, 30 fps, preset %s, crf %d, best of %d\n",
              scene.c_str(), frames, a.width, a.height, a.preset.c_str(), a.crf, a.repeat);

  // stages one at a time; every frame is kept for libx264 alone
  output::X264Bench alone({spec.render.width, spec.render.height, 30, a.crf, a.preset});
  benchStages(a, spec, alone);

  // the real pipeline (threads, queues, encoder, file) against x264 alone, interleaved and
  // repeated: this machine's speed drifts by 10 % from minute to minute
  output::X264BenchResult x264;
  TimedRun e2e{1e30, 0}, startup{1e30, 0};
  // x264 alone before the first end-to-end run, between any two, and after the last: each
  // end-to-end run is then compared with the mean of the x264 runs on either side of it, so
  // that a drift of the machine's speed during the pair cancels to first order
  std::vector<double> x264_fps, e2e_run_fps;
  auto runAlone = [&] {
    const output::X264BenchResult x = alone.run();
    if (x.fps > x264.fps) x264 = x;
    x264_fps.push_back(x.fps);
  };
  runAlone();
  for (int rep = 0; rep < a.repeat; ++rep) {
    const TimedRun run = timeRender(a, render, frames);
    if (run.seconds < e2e.seconds) e2e = run;
    e2e_run_fps.push_back(frames / run.seconds);
    runAlone();
    const TimedRun one = timeRender(a, render, 1);
    if (one.seconds < startup.seconds) startup = one;
  }
  std::vector<double> pair_ratios;
  for (size_t k = 0; k < e2e_run_fps.size(); ++k)
    pair_ratios.push_back(e2e_run_fps[k] / (0.5 * (x264_fps[k] + x264_fps[k + 1])));

  // anti-aliasing: analytic (the default) against 4x MSAA on the renderer's synthetic frame
  std::printf("  anti-aliasing on a synthetic %dx%d frame (3000 segments, 2000 arrows):\n", a.width, a.height);
  std::printf("    analytic: ");
  render::benchmarkScene(a.width, a.height, 30, 0);
  std::printf("    4x MSAA:  ");
  render::benchmarkScene(a.width, a.height, 30, 4);

  // the whole render, and the rate once running (a one-frame render is the start-up cost:
  // scene, simulation for the camera, GL context, shaders, fonts, opening x264, the file)
  const double e2e_fps = frames / e2e.seconds;
  const double steady_fps = frames > 1 ? (frames - 1) / (e2e.seconds - startup.seconds) : e2e_fps;
  std::printf("  end to end   %7.1f fps  (%d frames in %.2f s, CPU %.0f %%)\n", e2e_fps, frames,
              e2e.seconds, e2e.cpu_percent);
  std::printf("    start-up   %7.2f s    (a one-frame render)\n", startup.seconds);
  std::printf("    running    %7.1f fps  (after the first frame)\n", steady_fps);
  std::printf("  x264 alone   %7.1f fps  (CPU %.0f %%, the same %ld frames, pre-converted, encoder opened"
              " outside the timing)\n", x264.fps, x264.cpu_percent, x264.frames);
  std::printf("  end to end = %.0f %% of x264 alone; running = %.0f %%\n", 100 * e2e_fps / x264.fps,
              100 * steady_fps / x264.fps);
  // the machine's speed drifts: run by run, each against the x264 runs on either side of it
  std::sort(pair_ratios.begin(), pair_ratios.end());
  std::printf("    run by run  %.0f %% median (%.0f-%.0f %% over %zu runs, each against the x264 runs"
              " before and after it)\n",
              100 * pair_ratios[pair_ratios.size() / 2], 100 * pair_ratios.front(),
              100 * pair_ratios.back(), pair_ratios.size());
}

void benchStill(const BenchOptions& a, const std::string& exe) {
  // a fresh process, as a user runs it: start to exit
  const std::string out = (std::filesystem::temp_directory_path() / "ambient_bench_still.png").string();
  const std::string scene = a.scene;
  std::vector<std::string> argv_s = {exe, "render", scene, "-o", out, "--width", "1920", "--height", "1080", "-q"};
  std::vector<char*> argv;
  for (auto& s : argv_s) argv.push_back(s.data());
  argv.push_back(nullptr);
  double best = 1e9;
  for (int rep = 0; rep < 3; ++rep) {
    const auto t0 = Clock::now();
    pid_t pid;
    if (posix_spawn(&pid, exe.c_str(), nullptr, nullptr, argv.data(), environ) != 0)
      throw UsageError("cannot start " + exe);
    int status = 0;
    waitpid(pid, &status, 0);
    best = std::min(best, msSince(t0));
  }
  std::filesystem::remove(out);
  std::printf("still: 1920x1080 PNG of %s, process start to exit: %.0f ms (best of 3)\n",
              scene.c_str(), best);
}

void benchSweep() {
  const sim::SweepBenchmark b = sim::benchmarkFrequencySweep(0);
  std::printf("sweep: %d-point frequency sweep, T = 400, rtol 1e-10: %.2f s wall, %ld RHS evaluations, %d failed\n",
              b.points, b.wall_seconds, b.rhs_evaluations, b.failed);
}

void benchVortex() {
  for (int n : {100, 500, 2000}) {
    const sim::VortexBenchResult r = sim::benchmarkVortexVelocity(n, n <= 100 ? 20000 : n <= 500 ? 1000 : 60);
    std::printf("vortex: velocity of N = %4d: %.2f ns x N^2 per evaluation\n", n, r.ns_per_pair);
  }
  std::printf("vortex: 50-ejection PD run (thesis gains, rtol 1e-8): %.3f s\n", sim::benchmarkPdRun());
  // a 1080p flow-field frame with a 60×34 arrow grid around a cylinder and 40 vortices
  scene::SceneSpec spec;
  spec.system = "vortex";
  spec.model = sim::VortexSystemSpec{};
  spec.view.arrows_x = 60;
  spec.view.arrows_y = 34;
  spec.view.overlay = false;
  spec.render.width = 1920;
  spec.render.height = 1080;
  std::vector<double> x, y, k;
  for (int i = 0; i < 40; ++i) {
    x.push_back(1.6 + 0.2 * i);
    y.push_back((i % 2 ? 0.3 : -0.3));
    k.push_back(i % 2 ? -0.5 : 0.5);
  }
  viz::VortexHistory history;
  history.add({0, sim::VortexState(spec.vortex().body, {0, 0}, 0, {0.1, 0}, x, y, k)});
  viz::VortexView view(spec.view, spec.vortex().ejection, spec.title, spec.render.scale, 1920, 1080);
  render::OffscreenRenderer renderer({1920, 1080, 0, true, 0});  // as a video render: rasterize on this thread
  image::Image img;
  double build = 0, draw = 0;
  const int reps = 30;
  for (int i = 0; i < reps; ++i) {
    const auto t0 = Clock::now();
    const viz::Frame f = view.build(history, 0);
    build += msSince(t0);
    const auto t1 = Clock::now();
    renderer.draw(f, img);
    draw += msSince(t1);
  }
  std::printf("vortex: 1080p frame with 60x34 arrows: build %.2f ms, draw + read back %.2f ms\n",
              build / reps, draw / reps);
}

}  // namespace ambient::bench
