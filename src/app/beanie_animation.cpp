// The beanie animation: BeanieRun (sim) + BeanieView (viz) on the timeline's sample grid.
#include <memory>

#include "app/animation.h"
#include "app/errors.h"
#include "sim/beanie_system.h"
#include "viz/beanie_view.h"

namespace ambient::app {
namespace {

class BeanieAnimation : public Animation {
 public:
  BeanieAnimation(const scene::SceneSpec& spec, const Timeline& tl, int width, int height)
      : spec_(spec), timeline_(tl), view_(spec_, width, height) {
    restart();
  }

  void prepare(double t_last) override {
    // the extent of the whole run on the same grid the trails use
    viz::BeanieExtents extents;
    for (long k = 0;; ++k) {
      const double t = std::min(timeline_.sampleTime(k), t_last);
      advance(t);
      extents.add(viz::sampleBeanies(run_->system(), t, run_->state()));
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
      last_ = viz::sampleBeanies(run_->system(), ts, run_->state());
      view_.record(last_);
    }
    if (last_.t != t) {
      advance(t);
      last_ = viz::sampleBeanies(run_->system(), t, run_->state());
      view_.record(last_);
    }
    return view_.build(last_);
  }

  long rhsEvaluations() const override { return rhs_total_ + run_->rhsEvaluations(); }

 private:
  void restart() {
    if (run_) rhs_total_ += run_->rhsEvaluations();
    run_ = std::make_unique<sim::BeanieRun>(spec_.beanie, spec_.simulate.integrator());
    next_sample_ = 0;
    last_ = {};
    last_.t = -1;
  }

  void advance(double t) {
    if (!run_->advanceTo(t))
      throw SimulationError("simulation of " + spec_.path + " failed: " + run_->status().message);
  }

  scene::SceneSpec spec_;
  Timeline timeline_;
  viz::BeanieView view_;
  std::unique_ptr<sim::BeanieRun> run_;
  long next_sample_ = 0;
  long rhs_total_ = 0;
  viz::BeanieSample last_;
};

}  // namespace

std::unique_ptr<Animation> makeBeanieAnimation(const scene::SceneSpec& spec, const Timeline& tl,
                                               int width, int height) {
  return std::make_unique<BeanieAnimation>(spec, tl, width, height);
}

}  // namespace ambient::app
