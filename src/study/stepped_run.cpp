// Stepped runs and their pictures (stepped_run.h) of a system that gives none of its own
// (system_traits.h makes them of a system's traits): made of its sampler and its animation.
#include "study/stepped_run.h"

#include "study/errors.h"
#include "study/system.h"

namespace ambient::study {
namespace {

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
