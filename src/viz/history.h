#pragma once
// History: the samples of a run in time order, owned by the animation that records them. A
// view builds the picture at any time t from it (the sample at t, and the trails and ghosts of
// the samples before t), so a frame can be asked for at any t in any order: a viewer scrubs
// back or pauses without re-simulating.
//
// Memory policy: at most `capacity` samples (default 65 536: 9 min of 30 fps video at 4 trail
// samples per frame). When an append would exceed it, every other sample of the older half is
// dropped, so a long run keeps its whole trail, at half the time resolution far back, and the
// memory stays bounded. The newest half is never thinned.
#include <algorithm>
#include <cstddef>
#include <deque>

namespace ambient::viz {

template <class Sample>  // Sample has a `double t` (s)
class History {
 public:
  explicit History(size_t capacity = 65536) : capacity_(std::max<size_t>(capacity, 4)) {}

  // Adds a sample at its place in time order, after any held at the same time (a run that
  // stands still draws every sample of its trail, as recorded).
  void add(Sample s) {
    const auto at = std::upper_bound(samples_.begin(), samples_.end(), s.t,
                                     [](double t, const Sample& a) { return t < a.t; });
    samples_.insert(at, std::move(s));
    if (samples_.size() > capacity_) thin();
  }

  // the (last added) sample at exactly t, or nullptr
  const Sample* at(double t) const {
    const size_t i = countUpTo(t);
    return i > 0 && samples_[i - 1].t == t ? &samples_[i - 1] : nullptr;
  }
  // how many samples have a time <= t (they are samples()[0 .. n))
  size_t countUpTo(double t) const {
    return std::upper_bound(samples_.begin(), samples_.end(), t,
                            [](double t, const Sample& a) { return t < a.t; }) - samples_.begin();
  }
  // the first sample with a time >= t
  size_t firstFrom(double t) const {
    return std::lower_bound(samples_.begin(), samples_.end(), t,
                            [](const Sample& a, double t) { return a.t < t; }) - samples_.begin();
  }
  bool empty() const { return samples_.empty(); }
  size_t size() const { return samples_.size(); }
  double lastTime() const { return samples_.empty() ? -1 : samples_.back().t; }
  const Sample& operator[](size_t i) const { return samples_[i]; }
  void clear() { samples_.clear(); }

 private:
  // drops every other sample of the older half (the oldest sample kept)
  void thin() {
    const size_t old_half = samples_.size() / 2;
    std::deque<Sample> kept;
    for (size_t i = 0; i < samples_.size(); ++i)
      if (i >= old_half || i % 2 == 0) kept.push_back(std::move(samples_[i]));
    samples_ = std::move(kept);
  }

  size_t capacity_;
  std::deque<Sample> samples_;
};

}  // namespace ambient::viz
