#pragma once
// The animation of one system, generic over it: a simulation run sampled on the timeline's
// trail grid into a history, and a view that draws the frame at t from that history. A System
// provides
//   Run, View, Extents, Sample;  makeRun(spec);  makeView(spec, w, h);  addExtent(extents, run);
//   sample(run) (the Sample at run.time());  build(view, history, t).
#include <algorithm>
#include <memory>

#include "study/animation.h"
#include "study/errors.h"
#include "viz/history.h"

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
      advance(*run_, t);
      System::addExtent(extents, *run_);
      if (t >= t_last) break;
    }
    view_.setExtents(extents);
    restart();
  }

  viz::Frame frameAt(double t) override {
    if (t > history_.lastTime()) {
      // ahead: every grid sample up to t, then t itself when it falls between grid points
      for (;; ++next_sample_) {
        const double ts = timeline_.sampleTime(next_sample_);
        if (ts > t) break;
        advance(*run_, ts);
        history_.add(System::sample(*run_));
      }
      if (history_.lastTime() != t) {
        advance(*run_, t);
        history_.add(System::sample(*run_));
      }
    } else if (!history_.at(t)) {
      // back, between samples: a fresh run to t (dense output: the same state)
      auto run = System::makeRun(spec_);
      advance(*run, t);
      history_.add(System::sample(*run));
      rhs_total_ += run->rhsEvaluations();
    }
    return System::build(view_, history_, t);
  }

  long rhsEvaluations() const override { return rhs_total_ + run_->rhsEvaluations(); }

 private:
  void restart() {
    if (run_) rhs_total_ += run_->rhsEvaluations();
    run_ = System::makeRun(spec_);
    next_sample_ = 0;
    history_.clear();
  }

  void advance(typename System::Run& run, double t) {
    if (!run.advanceTo(t))
      throw SimulationError("simulation of " + spec_.path + " failed: " + run.status().message);
  }

  scene::SceneSpec spec_;
  Timeline timeline_;
  typename System::View view_;
  std::unique_ptr<typename System::Run> run_;
  viz::History<typename System::Sample> history_;
  long next_sample_ = 0;
  long rhs_total_ = 0;
};

}  // namespace ambient::study
