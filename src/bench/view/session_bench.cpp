// The session benchmark: frame rate with the panels open, and edit-to-frame latency.
#include "bench/view/session_bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <vector>

#include "viewer/session.h"

namespace ambient::viewer {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// the q-quantile (0..1) of v, the nearest rank
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t rank = static_cast<size_t>(std::ceil(q * static_cast<double>(v.size())));
  return v[std::clamp<size_t>(rank, 1, v.size()) - 1];
}
double median(const std::vector<double>& v) { return quantile(v, 0.5); }

}  // namespace

ViewBenchResult benchmarkView(const std::string& scene, int width, int height, int frames,
                              const std::string& edit_key, const std::string& value_a,
                              const std::string& value_b, int edits, double edit_at) {
  SessionOptions o;
  o.scene = scene;
  o.width = width;
  o.height = height;
  o.playing = true;
  Session s(o);
  s.waitForSimulation(600);
  for (int i = 0; i < 5; ++i) s.render();  // first frames build fonts and caches

  // playing at the scene's pace, panels open
  ViewBenchResult r;
  std::vector<double> per_frame;
  const std::clock_t cpu0 = std::clock();
  const auto t0 = Clock::now();
  for (int i = 0; i < frames; ++i) {
    const auto f0 = Clock::now();
    s.tick(1.0 / 30);
    s.render();
    per_frame.push_back(msSince(f0));
  }
  r.fps = frames / (msSince(t0) / 1000);
  r.cpu_ms_per_frame = 1000.0 * double(std::clock() - cpu0) / CLOCKS_PER_SEC / frames;
  r.frame_ms_median = median(per_frame);

  // the same without the panels (Tab): what the panels cost
  s.panels().all = false;
  const std::clock_t cpu1 = std::clock();
  for (int i = 0; i < frames / 3; ++i) {
    s.tick(1.0 / 30);
    s.render();
  }
  r.cpu_ms_per_frame_hidden = 1000.0 * double(std::clock() - cpu1) / CLOCKS_PER_SEC / (frames / 3);
  s.panels().all = true;

  // edits: from the call to the first frame that shows the new run at the playhead
  std::vector<double> latency;
  s.playback().setPlaying(false);
  for (int i = 0; i < edits; ++i) {
    s.playback().seek(edit_at);
    s.render();
    const auto e0 = Clock::now();
    s.edit(edit_key, i % 2 ? value_a : value_b);
    while (s.shownGeneration() != s.generation()) s.render();
    latency.push_back(msSince(e0));
    s.waitForSimulation(600);
  }
  r.edit_ms_median = median(latency);
  r.edit_ms_p95 = quantile(latency, 0.95);
  r.edit_ms_max = latency.empty() ? 0 : *std::max_element(latency.begin(), latency.end());
  return r;
}

}  // namespace ambient::viewer
