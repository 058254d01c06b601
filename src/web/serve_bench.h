#pragma once
// `ambient bench serve`: a server in this process and a WebSocket client beside it, measured
// from the client (a benchmark: it prints, never asserts).
#include <string>

namespace ambient::web {

struct ServeBenchResult {
  double fps = 0;                  // frames/s delivered to the client while playing
  double kbytes_per_frame = 0;     // JPEG
  double latency_ms_median = 0;    // an input (a key toggling the help panel) to the first
  double latency_ms_p95 = 0;       // frame that shows it, as the client sees it
  int latency_samples = 0;
};

// Serves `scene` at width × height for the client: `seconds` of playing, then `inputs` inputs.
ServeBenchResult benchmarkServe(const std::string& scene, int width, int height, double seconds, int inputs);

}  // namespace ambient::web
