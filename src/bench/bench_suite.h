#pragma once
// The benchmarks behind `ambient bench`: each prints its numbers on stdout.
//   render  the first frames of a scene at 1920×1080, 30 fps: ms per stage, end-to-end fps,
//           beside libx264 alone at the same preset and crf
//   still   a 1080p PNG still, process start to exit
//   sweep   the 71-point frequency sweep at T = 400, rtol 1e-10
//   vortex  velocity evaluation ns/N², the 50-ejection PD run, a 1080p frame with 60×34 arrows
#include <functional>
#include <string>
#include <vector>

#include "scene/scene_spec.h"
#include "study/timeline.h"

namespace ambient::bench {

struct BenchOptions {
  int frames = 300;
  int width = 1920, height = 1080;
  std::string scene;               // the scene benchmarked (render, still)
  std::string preset = "veryfast";
  int crf = 20;
  int repeat = 3;                  // render benchmark: runs of each kind, best kept
};

// The front-end's own video render: the first `frames` frames of `scene` with the overrides
// `sets` into the MP4 file `output`, as a user's render does it (threads, queues, encoder).
using RenderVideo = std::function<void(const std::string& scene, const std::vector<std::string>& sets,
                                       const std::string& output, int frames)>;

// The "simulate" stage: the scene's system run over the trail grid of the first `frames`
// frames, as the animation walks it. Returns its right-hand-side evaluations; throws
// SimulationError when the run fails.
long simulateFrames(const scene::SceneSpec& spec, const study::Timeline& tl, int frames);

// stage costs one at a time, then `render` end to end against libx264 alone, interleaved
void benchRender(const BenchOptions& o, const RenderVideo& render);
// `exe render <scene> -o still.png` at 1080p in a fresh process, start to exit
void benchStill(const BenchOptions& o, const std::string& exe);
void benchSweep();
void benchVortex();

}  // namespace ambient::bench
