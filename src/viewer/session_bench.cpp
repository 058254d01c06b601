// The session benchmark: frame rate with the panels open, and edit-to-frame latency.
#include "viewer/session_bench.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <vector>

#include "viewer/session.h"

namespace ambient::viewer {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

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
  r.edit_ms_max = latency.empty() ? 0 : *std::max_element(latency.begin(), latency.end());
  return r;
}

}  // namespace ambient::viewer
