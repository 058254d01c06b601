#pragma once
// Sessions for tests, their options and what the core shows; no ImGui, no GL (the core's
// tests use it alone, tests/viewer/session_driver.h adds scripted input to a Session).
#include <cmath>
#include <string>
#include <vector>

#include "viewer/session_core.h"

namespace ambient::viewer::testing {

inline std::string scenePath(const std::string& name) { return std::string(AMBIENT_SOURCE_DIR) + "/scenes/" + name; }

// a paused 640 × 360 core of a scene in scenes/
inline SessionOptions options(const std::string& scene, std::vector<std::string> sets = {}) {
  SessionOptions o;
  o.scene = scenePath(scene);
  o.sets = std::move(sets);
  o.width = 640;
  o.height = 360;
  o.playing = false;
  return o;
}

// the time of the sample the last frame showed (its row's t), NaN if none
inline double shownTime(const SessionCore& c) {
  double t = NAN;
  c.history().read([&](const HistoryData& h) {
    const long i = c.shownSample() - h.status.dropped;
    if (i >= 0 && i < static_cast<long>(h.rows.size())) t = h.rows[i][0];
  });
  return t;
}

}  // namespace ambient::viewer::testing
