#pragma once
// Which simulated times become frames: [render] duration seconds of video at fps, with the
// simulated span [0, t_end] mapped onto it. Trails are sampled on a finer grid of the same
// spacing everywhere, so a still at a frame's time shows exactly what that video frame shows.
#include <cmath>

#include "scene/scene_spec.h"

namespace ambient::study {

struct Timeline {
  double t_end = 0;     // s, simulated
  int frames = 2;       // frame i at t = i·t_end/(frames − 1)
  int substeps = 4;     // trail samples per frame interval

  static Timeline of(const scene::SceneSpec& spec) {
    Timeline tl;
    tl.t_end = spec.simulate.t_end;
    const double video_s = spec.render.duration > 0 ? spec.render.duration : spec.simulate.t_end;
    tl.frames = std::max(2, static_cast<int>(std::lround(video_s * spec.render.fps)) + 1);
    return tl;
  }
  double frameTime(int i) const { return t_end * i / (frames - 1); }
  // trail sample k; sample k·substeps is frame k exactly (same arithmetic, same double)
  double sampleTime(long k) const {
    return t_end * static_cast<double>(k) / (static_cast<double>(frames - 1) * substeps);
  }
  double sampleInterval() const { return t_end / ((frames - 1) * static_cast<double>(substeps)); }
};

}  // namespace ambient::study
