// Stepped runs and their pictures (stepped_run.h): the built-in systems' from their traits,
// any other system's from its sampler and its animation.
#include "study/stepped_run.h"

#include "study/builtin_systems.h"
#include "study/builtin_traits.h"
#include "study/errors.h"
#include "study/system.h"
#include "viz/history.h"

namespace ambient::study {
namespace {

// a built-in run: the system's own sample, its row computed once here
template <class T>
class TraitSteppedRun : public SteppedRun {
 public:
  explicit TraitSteppedRun(const scene::SceneSpec& spec) : run_(T::makeRun(spec)) {}
  bool advanceTo(double t) override { return run_->advanceTo(t); }
  RunSample sample() const override {
    auto s = std::make_shared<typename T::Sample>(T::sample(*run_));
    RunSample out;
    out.t = s->t;
    T::row(*s, out.row);
    out.state = std::move(s);
    return out;
  }
  std::string failure() const override { return run_->status().message; }
  long rhsEvaluations() const override { return run_->rhsEvaluations(); }
  double stepSize() const override { return run_->lastStepSize(); }
  bool continueWith(const scene::SceneSpec& spec) override { return T::continueWith(*run_, spec); }

 private:
  std::unique_ptr<typename T::Run> run_;
};

// a built-in system's pictures: its view over a history fed from the samples given
template <class T>
class TraitPictures : public SamplePictures {
 public:
  TraitPictures(const scene::SceneSpec& spec, int w, int h) : view_(T::makeView(spec, w, h)), width_(w), height_(h) {}

  viz::Frame frame(const std::vector<RunSample>& samples, long k) override {
    // the camera frames every sample given; the view's history takes those up to k it has not
    // seen (going back needs nothing: the views draw the trails of the samples up to t)
    for (; framed_ < static_cast<long>(samples.size()); ++framed_) T::addSampleExtent(extents_, of(samples[framed_]));
    for (; recorded_ <= k; ++recorded_) history_.add(of(samples[recorded_]));
    view_.setExtents(extents_);
    return T::build(view_, history_, samples[k].t);
  }
  int width() const override { return width_; }
  int height() const override { return height_; }

 private:
  static const typename T::Sample& of(const RunSample& s) {
    return *static_cast<const typename T::Sample*>(s.state.get());
  }
  typename T::View view_;
  typename T::Extents extents_;
  viz::History<typename T::Sample> history_;
  long recorded_ = 0;  // samples [0, recorded_) are in history_
  long framed_ = 0;    // samples [0, framed_) are in extents_
  int width_, height_;
};

// any other system: its sampler's rows (no state of its own)
class SamplerSteppedRun : public SteppedRun {
 public:
  explicit SamplerSteppedRun(const scene::SceneSpec& spec) : sampler_(systemOf(spec).sampler(spec)) {}
  bool advanceTo(double t) override {
    try {
      sampler_->sample(t, row_);
    } catch (const SimulationError& e) {
      failure_ = e.what();
      return false;
    }
    t_ = t;
    return true;
  }
  RunSample sample() const override { return {t_, row_, nullptr}; }
  std::string failure() const override { return failure_; }
  long rhsEvaluations() const override { return 0; }

 private:
  std::unique_ptr<RunSampler> sampler_;
  std::vector<double> row_;
  double t_ = 0;
  std::string failure_;
};

// any other system's pictures: its animation, prepared over the whole run as `render` does
class AnimationPictures : public SamplePictures {
 public:
  AnimationPictures(const scene::SceneSpec& spec, int w, int h)
      : animation_(systemOf(spec).animation(spec, Timeline::of(spec), w, h)), width_(w), height_(h) {
    animation_->prepare(spec.simulate.t_end);
  }
  viz::Frame frame(const std::vector<RunSample>& samples, long k) override { return animation_->frameAt(samples[k].t); }
  int width() const override { return width_; }
  int height() const override { return height_; }

 private:
  std::unique_ptr<Animation> animation_;
  int width_, height_;
};

}  // namespace

std::unique_ptr<SteppedRun> makeBeanieSteppedRun(const scene::SceneSpec& spec) {
  return std::make_unique<TraitSteppedRun<BeanieSystem>>(spec);
}
std::unique_ptr<SteppedRun> makeVortexSteppedRun(const scene::SceneSpec& spec) {
  return std::make_unique<TraitSteppedRun<VortexSystem>>(spec);
}
std::unique_ptr<SamplePictures> makeBeaniePictures(const scene::SceneSpec& spec, int w, int h) {
  return std::make_unique<TraitPictures<BeanieSystem>>(spec, w, h);
}
std::unique_ptr<SamplePictures> makeVortexPictures(const scene::SceneSpec& spec, int w, int h) {
  return std::make_unique<TraitPictures<VortexSystem>>(spec, w, h);
}

std::unique_ptr<SteppedRun> makeSteppedRun(const scene::SceneSpec& spec) {
  const SystemEntry& e = systemOf(spec);
  if (e.stepped) return e.stepped(spec);
  return std::make_unique<SamplerSteppedRun>(spec);
}

std::unique_ptr<SamplePictures> makeSamplePictures(const scene::SceneSpec& spec, int width, int height) {
  const SystemEntry& e = systemOf(spec);
  if (e.pictures) return e.pictures(spec, width, height);
  return std::make_unique<AnimationPictures>(spec, width, height);
}

std::vector<std::string> sampleColumns(const scene::SceneSpec& spec) { return systemOf(spec).sampler(spec)->columns(); }

}  // namespace ambient::study
