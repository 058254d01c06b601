#pragma once
// CameraTrack: the group camera. The box of the followed subject at every sample of a run (the
// animation gathers it in its pre-pass over [0, t_end]) becomes, after smoothing, a centre and
// a half-size at every time, so that a frame's camera is a pure function of t and the run:
// `render --at t` and frame t of a video show the same rectangle, whatever order frames are
// asked in.
//
// Smoothing, with a window of w (s, simulated):
//  1. centre: a line fitted to the boxes' centres by least squares with Gaussian weights
//     (σ = w/2, cut at ±w), taken at the sample (a weighted mean would lag at the run's ends);
//  2. half-size: per sample, the half-width and half-height the box needs around that centre;
//     the largest of these within ±w (the camera zooms out before the subject spreads);
//     then averaged with the same Gaussian over ±w. Each average mixes maxima that all include
//     the sample's own need, so the smoothed half-size never falls short of it: the subject is
//     inside the rectangle at every sample, and the margin covers the motion between samples.
#include <vector>

#include "viz/camera.h"

namespace ambient::viz {

class CameraTrack {
 public:
  // appends the subject's box at time t (s); times must not decrease
  void add(double t, const Extent& box);
  bool empty() const { return samples_.empty(); }

  // smooths the boxes added so far over a window of `window` seconds (0: no smoothing). Only
  // the samples whose windows reach the ones added since the last solve are computed again
  // (a viewer's growing run costs its new samples), with the same result as all anew.
  void solve(double window);
  void clear() { *this = CameraTrack(); }

  // the camera at time t (between samples: interpolated; before the first or after the last:
  // that sample's) for a view of aspect `aspect` (width / height), the subject's half-size
  // grown by `margin` × itself on every side, at least `min_span` tall. Needs solve().
  WorldRect rect(double t, double aspect, double margin, double min_span) const;
  // the centre alone, and the largest height the subject needs over the whole run at `aspect`
  // (for a constant-zoom camera)
  Vec2 centre(double t) const;
  double largestSpan(double aspect, double margin) const;

 private:
  struct Sample {
    double t;
    Extent box;
    double cx = 0, cy = 0;  // smoothed centre
    double need_x = 0, need_y = 0;  // half-size the box needs around (cx, cy)
    double max_x = 0, max_y = 0;    // the largest need within the window
    double hx = 0, hy = 0;  // smoothed half-size
  };
  // the two samples around t and the weight of the later one
  void bracket(double t, size_t& i, size_t& j, double& f) const;

  std::vector<Sample> samples_;
  size_t solved_ = 0;          // samples [0, solved_) were smoothed by the last solve
  double solved_window_ = -1;  // with this window
};

}  // namespace ambient::viz
