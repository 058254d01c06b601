// The group camera: the subject's boxes over a run, smoothed (see camera_track.h).
#include "viz/camera_track.h"

#include <algorithm>
#include <cmath>

namespace ambient::viz {

void CameraTrack::add(double t, const Extent& box) {
  if (!box.valid()) return;
  samples_.push_back({t, box});
}

namespace {

// the samples within ±window of sample i: [first, last)
template <class Samples>
std::pair<size_t, size_t> windowAround(const Samples& s, size_t i, double window) {
  size_t first = i, last = i + 1;
  while (first > 0 && s[i].t - s[first - 1].t <= window) --first;
  while (last < s.size() && s[last].t - s[i].t <= window) ++last;
  return {first, last};
}

// the Gaussian weight of a time difference dt with σ = window / 2 (1 when there is no window)
double weight(double dt, double window) {
  if (window <= 0) return 1;
  const double u = 2 * dt / window;
  return std::exp(-0.5 * u * u);
}

}  // namespace

void CameraTrack::solve(double window) {
  const size_t n = samples_.size();
  if (window != solved_window_) solved_ = 0;
  if (solved_ == n) return;
  // the samples that see a new one: within three windows (centre, maximum, average) before it
  size_t from = solved_;
  if (solved_ > 0)
    while (from > 0 && samples_[solved_].t - samples_[from - 1].t <= 3 * window) --from;
  // 1. the smoothed centre of the boxes (a line fitted by weighted least squares, its value at
  // the sample: unlike a weighted mean it does not lag behind a moving subject at the ends of
  // the run), and the half-size each box needs around it
  for (size_t i = from; i < n; ++i) {
    const auto [first, last] = windowAround(samples_, i, window);
    double s0 = 0, s1 = 0, s2 = 0, sx = 0, sy = 0, sxd = 0, syd = 0;
    for (size_t j = first; j < last; ++j) {
      const Extent& b = samples_[j].box;
      const double d = samples_[j].t - samples_[i].t, w = weight(d, window);
      const double x = 0.5 * (b.xmin + b.xmax), y = 0.5 * (b.ymin + b.ymax);
      s0 += w, s1 += w * d, s2 += w * d * d;
      sx += w * x, sy += w * y, sxd += w * x * d, syd += w * y * d;
    }
    const double det = s0 * s2 - s1 * s1;
    Sample& s = samples_[i];
    const bool line = det > 1e-12 * s0 * s2;
    s.cx = line ? (s2 * sx - s1 * sxd) / det : sx / s0;
    s.cy = line ? (s2 * sy - s1 * syd) / det : sy / s0;
    s.need_x = std::max(s.box.xmax - s.cx, s.cx - s.box.xmin);
    s.need_y = std::max(s.box.ymax - s.cy, s.cy - s.box.ymin);
  }
  // 2. the largest need within the window, then its average over the window (never below the
  // sample's own need: see the header)
  for (size_t i = from; i < n; ++i) {
    const auto [first, last] = windowAround(samples_, i, window);
    samples_[i].max_x = samples_[i].max_y = 0;
    for (size_t j = first; j < last; ++j) {
      samples_[i].max_x = std::max(samples_[i].max_x, samples_[j].need_x);
      samples_[i].max_y = std::max(samples_[i].max_y, samples_[j].need_y);
    }
  }
  for (size_t i = from; i < n; ++i) {
    const auto [first, last] = windowAround(samples_, i, window);
    double sx = 0, sy = 0, sw = 0;
    for (size_t j = first; j < last; ++j) {
      const double w = weight(samples_[j].t - samples_[i].t, window);
      sx += w * samples_[j].max_x;
      sy += w * samples_[j].max_y;
      sw += w;
    }
    samples_[i].hx = sx / sw;
    samples_[i].hy = sy / sw;
  }
  solved_ = n;
  solved_window_ = window;
}

void CameraTrack::bracket(double t, size_t& i, size_t& j, double& f) const {
  const auto after = std::upper_bound(samples_.begin(), samples_.end(), t,
                                      [](double t, const Sample& s) { return t < s.t; });
  j = std::min<size_t>(after - samples_.begin(), samples_.size() - 1);
  i = j > 0 && samples_[j].t > t ? j - 1 : j;
  const double dt = samples_[j].t - samples_[i].t;
  f = dt > 0 ? std::clamp((t - samples_[i].t) / dt, 0.0, 1.0) : 0.0;
}

Vec2 CameraTrack::centre(double t) const {
  if (samples_.empty()) return {0, 0};
  size_t i, j;
  double f;
  bracket(t, i, j, f);
  const Sample &a = samples_[i], &b = samples_[j];
  return {float(a.cx + f * (b.cx - a.cx)), float(a.cy + f * (b.cy - a.cy))};
}

WorldRect CameraTrack::rect(double t, double aspect, double margin, double min_span) const {
  if (samples_.empty()) return centredRect(0, 0, min_span, aspect);
  size_t i, j;
  double f;
  bracket(t, i, j, f);
  const Sample &a = samples_[i], &b = samples_[j];
  const double cx = a.cx + f * (b.cx - a.cx), cy = a.cy + f * (b.cy - a.cy);
  const double hx = a.hx + f * (b.hx - a.hx), hy = a.hy + f * (b.hy - a.hy);
  const double span = std::max({2 * hy * (1 + 2 * margin), 2 * hx * (1 + 2 * margin) / aspect, min_span});
  return centredRect(cx, cy, span, aspect);
}

double CameraTrack::largestSpan(double aspect, double margin) const {
  double span = 0;
  for (const Sample& s : samples_)
    span = std::max({span, 2 * s.hy * (1 + 2 * margin), 2 * s.hx * (1 + 2 * margin) / aspect});
  return span;
}

}  // namespace ambient::viz
