// The playhead: speed, loop, steps, and the sample it shows.
#include "viewer/playback.h"

#include <algorithm>
#include <cmath>

namespace ambient::viewer {

Playback::Playback(const Timeline& timeline, double video_seconds) : timeline_(timeline) {
  pace_ = video_seconds > 0 ? timeline.t_end / video_seconds : 1;
}

long Playback::sampleIndex(long available) const {
  // the grid sample at or just before the playhead (a tiny tolerance for rounding)
  if (available <= 0) return -1;
  const long k = static_cast<long>(std::floor(t_ / timeline_.sampleInterval() + 1e-6));
  return std::clamp(k, 0L, available - 1);
}

int Playback::frameIndex() const {
  return static_cast<int>(std::lround(t_ / timeline_.sampleInterval())) / timeline_.substeps;
}

void Playback::advance(double wall_s, long available) {
  if (!playing_ || available <= 0) return;
  const double t_end = timeline_.t_end;
  const double simulated = timeline_.sampleTime(available - 1);
  double t = t_ + wall_s * speed_ * pace_;
  // hold at the simulation's front until it has caught up
  if (t > simulated && simulated < t_end) t = simulated;
  if (t >= t_end) {
    if (loop_ && t_ >= t_end) t = 0;  // loop once the end has been shown
    else {
      t = t_end;
      if (!loop_) playing_ = false;
    }
  }
  t_ = t;
}

void Playback::step(int frames) {
  playing_ = false;
  const long k = static_cast<long>(std::lround(t_ / timeline_.sampleInterval()));
  const long per_frame = timeline_.substeps;
  const long frame = k / per_frame + frames;
  const long last = static_cast<long>(timeline_.frames) - 1;
  t_ = timeline_.sampleTime(std::clamp(frame, 0L, last) * per_frame);
}

void Playback::seek(double t) { t_ = std::clamp(t, 0.0, timeline_.t_end); }

void Playback::setSpeed(double s) { speed_ = std::clamp(s, 0.1, 10.0); }

}  // namespace ambient::viewer
