#pragma once
// The animation of one system, generic over it: a simulation run sampled on the timeline's
// trail grid, a view that records every sample and draws a frame. A System provides
//   Run, View, Extents;  makeRun(spec);  makeView(spec, w, h);  addExtent(extents, run);  record(view, run);
//   build(view, run)  (the picture at run.time()).
#include <algorithm>
#include <memory>

#include "study/animation.h"
#include "study/errors.h"

namespace ambient::study {

template <class System>
class GridAnimation : public Animation {
 public:
  GridAnimation(const scene::SceneSpec& spec, const Timeline& tl, int width, int height)
      : spec_(spec), timeline_(tl), view_(System::makeView(spec, width, height)) {
    restart();
  }

  void prepare(double t_last) override {
    // the extent of the whole run on the same grid the trails use
    typename System::Extents extents;
    for (long k = 0;; ++k) {
      const double t = std::min(timeline_.sampleTime(k), t_last);
      advance(t);
      System::addExtent(extents, *run_);
      if (t >= t_last) break;
    }
    view_.setExtents(extents);
    restart();
  }

  viz::Frame frameAt(double t) override {
    // record every grid sample up to t, then t itself when it falls between grid points
    for (;; ++next_sample_) {
      const double ts = timeline_.sampleTime(next_sample_);
      if (ts > t) break;
      advance(ts);
      System::record(view_, *run_);
      last_t_ = ts;
    }
    if (last_t_ != t) {
      advance(t);
      System::record(view_, *run_);
      last_t_ = t;
    }
    return System::build(view_, *run_);
  }

  long rhsEvaluations() const override { return rhs_total_ + run_->rhsEvaluations(); }

 private:
  void restart() {
    if (run_) rhs_total_ += run_->rhsEvaluations();
    run_ = System::makeRun(spec_);
    next_sample_ = 0;
    last_t_ = -1;
  }

  void advance(double t) {
    if (!run_->advanceTo(t))
      throw SimulationError("simulation of " + spec_.path + " failed: " + run_->status().message);
  }

  scene::SceneSpec spec_;
  Timeline timeline_;
  typename System::View view_;
  std::unique_ptr<typename System::Run> run_;
  long next_sample_ = 0;
  long rhs_total_ = 0;
  double last_t_ = -1;
};

}  // namespace ambient::study
