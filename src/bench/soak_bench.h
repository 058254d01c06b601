#pragma once
// The soak benchmark behind `ambient bench soak`: one long video through the real render
// pipeline (pipeline/pipeline.h), with the process's resident memory and the frame rate printed
// at intervals, so that a leak or a slowdown over minutes of video shows as a trend. Flat is
// the goal (docs/benchmarks.md, "Soak").
#include <string>

namespace ambient::bench {

struct SoakOptions {
  std::string scene;        // the scene (its simulated span is stretched to the video's)
  double video_s = 600;     // s of video at the scene's fps (10 minutes)
  int width = 1920, height = 1080;
  int report_every = 1800;  // frames between two printed rows (1 min of 30 fps video)
};

// Renders the video to a temporary MP4 (removed at the end), printing one row per
// `report_every` frames: frames so far, wall time, fps over the last interval, RSS and peak
// RSS. Stops early, still printing its summary, when a stop is requested (Ctrl-C); returns
// whether it did.
bool benchSoak(const SoakOptions& o);

}  // namespace ambient::bench
