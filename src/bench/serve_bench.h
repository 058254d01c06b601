#pragma once
// `ambient bench serve`: a server in this process and a WebSocket client beside it, measured
// from the client (a benchmark: it prints, never asserts).
#include <string>

#include "web/messages.h"

namespace ambient::web {

struct ServeBenchResult {
  double fps = 0;                  // frames/s delivered to the client while playing
  double kbytes_per_frame = 0;     // JPEG or H.264, with the header
  int key_frames = 0;              // H.264 IDRs among the frames while playing
  double latency_ms_median = 0;    // an input (a key toggling the help panel) to the first
  double latency_ms_p95 = 0;       // frame that shows it, as the client sees it
  int latency_samples = 0;
  double load_before = 0;          // the 1-minute load average when it started (another build?)
};

// Serves `scene` at width × height to a client asking for `codec`: `inputs` inputs, then
// `seconds` of playing.
ServeBenchResult benchmarkServe(const std::string& scene, int width, int height, double seconds, int inputs,
                                Codec codec = Codec::Jpeg);

}  // namespace ambient::web
