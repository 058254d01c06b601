#pragma once
// libx264 alone, for `ambient bench`: the encoder's ceiling on the very frames a render
// produced, so the end-to-end figure can be read against it. Frames are converted to yuv420p
// as they are added (not timed) and then encoded back to back with the MP4 sink's settings,
// with no conversion, muxing or drawing competing for the cores.
#include <memory>

#include "image/image.h"
#include "output/mp4_sink.h"

namespace ambient::output {

// user + system CPU seconds of the whole process so far (every thread included)
double processCpuSeconds();

struct X264BenchResult {
  long frames = 0;
  double fps = 0.0;          // frames per wall-clock second, flush included
  double cpu_percent = 0.0;  // process CPU time / wall time while encoding (200 = two cores)
};

class X264Bench {
 public:
  // Opens nothing yet; `options` are the sink's (size, fps, crf, preset, profile, threads).
  explicit X264Bench(const Mp4Options& options);
  ~X264Bench();

  // Keeps `frame` (options.width x options.height) as yuv420p: 1.5 bytes per pixel.
  void add(const image::Image& frame);
  // Encodes every added frame once, in order, and drains the encoder. Throws EncodeError if
  // nothing was added, the encoder cannot be opened, or it returns fewer packets than frames.
  X264BenchResult run();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ambient::output
