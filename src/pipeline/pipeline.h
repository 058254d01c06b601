#pragma once
// The render pipeline: a simulation thread builds plain-data frames into a small blocking
// queue; the calling thread owns the GL context and draws them; an MP4 sink encodes on its own
// thread behind another bounded queue. Memory stays flat whatever the length. Front-ends add
// what is theirs through hooks: stopping on a signal, a progress bar, thread priorities.
#include <functional>
#include <string>

#include "scene/scene_spec.h"
#include "viz/frame.h"

namespace ambient::pipeline {

// Rows per read back band of a video frame (render::Renderer::drawInBands): 32 rows of 1080p
// RGBA are 240 KB, which stay in the core's L2 cache from read back to conversion.
constexpr int kVideoBandRows = 32;

enum class FrameOutput { Sequence, Video };

struct PipelineJob {
  FrameOutput output = FrameOutput::Sequence;
  std::string path;              // the video (.mp4, .gif, .webm, .mov), or the PNG sequence's directory
  int first = 0, last = 0;       // frames [first, last); a video numbers them from 0
  std::function<viz::Frame(int)> frameAt;  // on the simulation thread, i increasing
  bool transparent = false;      // frames over a transparent background: alpha kept (PNG,
                                 // WebM, MOV), straight as files store it
  int rasterizer_threads = -1;   // llvmpipe's LP_NUM_THREADS (render::RenderOptions; -1: as set)
};

struct PipelineHooks {
  std::function<bool()> stop;              // polled before each frame: true ends the run early
  std::function<void(long)> progress;      // frames written so far, after each
  // video only: called on the simulation thread when it starts, and on this thread once the
  // encoder has started its own threads (e.g. to lower their priority below the encoder's)
  std::function<void()> tune_thread;
};

struct PipelineResult {
  int written = 0;        // frames handed to the sink
  bool stopped = false;   // hooks.stop asked to end early
};

// Runs the job at `render`'s size, rate and encoder settings. The output is complete when
// written > 0 (a stopped run keeps the frames written), removed when nothing was written.
// Rethrows the simulation thread's error (SimulationError) after removing the output.
PipelineResult runPipeline(const scene::RenderSpec& render, const PipelineJob& job,
                           const PipelineHooks& hooks);

// one picture into a PNG file (its directory created if needed)
void writeStill(const viz::Frame& frame, int msaa, const std::string& path);

}  // namespace ambient::pipeline
