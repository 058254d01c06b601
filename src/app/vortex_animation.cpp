// The vortex animation: VortexRun (sim) + VortexView (viz) on the timeline's sample grid.
#include <memory>

#include "app/animation.h"
#include "app/errors.h"
#include "sim/vortex_system.h"
#include "viz/vortex_view.h"

namespace ambient::app {
namespace {

class VortexAnimation : public Animation {
 public:
  VortexAnimation(const scene::SceneSpec& spec, const Timeline& tl, int width, int height)
      : spec_(spec), timeline_(tl), view_(spec_, width, height) {
    restart();
  }

  void prepare(double t_last) override {
    // the body's path over the whole run, for the fixed "fit" camera
    viz::VortexExtents extents;
    for (long k = 0;; ++k) {
      const double t = std::min(timeline_.sampleTime(k), t_last);
      advance(t);
      extents.add(run_->state());
      if (t >= t_last) break;
    }
    view_.setExtents(extents);
    restart();
  }

  viz::Frame frameAt(double t) override {
    for (;; ++next_sample_) {
      const double ts = timeline_.sampleTime(next_sample_);
      if (ts > t) break;
      advance(ts);
      view_.record(ts, run_->state());
      last_t_ = ts;
    }
    if (last_t_ != t) {
      advance(t);
      view_.record(t, run_->state());
      last_t_ = t;
    }
    return view_.build(t, run_->state());
  }

  long rhsEvaluations() const override { return rhs_total_ + run_->rhsEvaluations(); }

 private:
  void restart() {
    if (run_) rhs_total_ += run_->rhsEvaluations();
    run_ = std::make_unique<sim::VortexRun>(spec_.vortex, spec_.simulate.integrator());
    next_sample_ = 0;
    last_t_ = -1;
  }

  void advance(double t) {
    if (!run_->advanceTo(t))
      throw SimulationError("simulation of " + spec_.path + " failed: " + run_->status().message);
  }

  scene::SceneSpec spec_;
  Timeline timeline_;
  viz::VortexView view_;
  std::unique_ptr<sim::VortexRun> run_;
  long next_sample_ = 0;
  long rhs_total_ = 0;
  double last_t_ = -1;
};

}  // namespace

std::unique_ptr<Animation> makeVortexAnimation(const scene::SceneSpec& spec, const Timeline& tl,
                                               int width, int height) {
  return std::make_unique<VortexAnimation>(spec, tl, width, height);
}

}  // namespace ambient::app
