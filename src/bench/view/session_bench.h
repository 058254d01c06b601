#pragma once
// `ambient bench view`: how interactive the session is (a benchmark: it prints, never asserts).
#include <string>

namespace ambient::viewer {

struct ViewBenchResult {
  double fps = 0;                 // frames/s of tick + render with every panel open, playing
  double frame_ms_median = 0;     // per frame, median
  double cpu_ms_per_frame = 0;    // process CPU time (every thread, llvmpipe's too) per frame:
                                  // what other load on the machine does not change
  double cpu_ms_per_frame_hidden = 0;  // the same with every panel hidden (Tab)
  double edit_ms_median = 0;      // an edit to the first frame drawn from the new run, median
  double edit_ms_p95 = 0;         // 95th percentile
  double edit_ms_max = 0;
};

// Plays `scene` in a session of width × height px for `frames` frames after its run is
// simulated, then times `edits` edits of `edit_key` (alternating two values) from the call to
// the first frame of the re-simulated run, with the playhead at `edit_at` s.
ViewBenchResult benchmarkView(const std::string& scene, int width, int height, int frames,
                              const std::string& edit_key, const std::string& value_a,
                              const std::string& value_b, int edits, double edit_at);

}  // namespace ambient::viewer
