#pragma once
// The public traits template of a system: a system whose run, view and sample are types of
// its own writes one traits struct and registers it with registerSystemOf<Traits>(entry),
// which makes its run, animation (grid_animation.h), stepped run and pictures (stepped_run.h)
// of the traits. A Traits provides
//   Run, View, Extents, Sample;  makeRun(spec) -> unique_ptr<Run>;  makeView(spec, w, h);
//   sample(run);  addExtent(extents, run);  addSampleExtent(extents, sample);
//   build(view, history, t);  row(sample, row);  continueWith(run, spec)
// and its Run: advanceTo(t), status().message, rhsEvaluations(), lastStepSize(), time().
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "scene/scene_spec.h"
#include "study/grid_animation.h"
#include "study/stepped_run.h"
#include "study/system.h"
#include "viz/history.h"

namespace ambient::study {

// a sim run (advanceTo, status, rhsEvaluations) behind the system interface
template <class T>
class TraitRun : public SystemRun {
 public:
  explicit TraitRun(const scene::SceneSpec& spec) : run_(T::makeRun(spec)) {}
  bool advanceTo(double t) override { return run_->advanceTo(t); }
  std::string failure() const override { return run_->status().message; }
  long rhsEvaluations() const override { return run_->rhsEvaluations(); }

 private:
  std::unique_ptr<typename T::Run> run_;
};

// a stepped run of the traits T: the system's own sample, its row computed once here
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

// the pictures of the traits T: its view over a history fed from the samples given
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

// Registers `entry` (its sections and whatever it sets itself) with the run, animation,
// stepped run and pictures of Traits filled in where the entry leaves them empty.
template <class Traits>
void registerSystemOf(SystemEntry entry) {
  if (!entry.run)
    entry.run = [](const scene::SceneSpec& s) -> std::unique_ptr<SystemRun> {
      return std::make_unique<TraitRun<Traits>>(s);
    };
  if (!entry.animation)
    entry.animation = [](const scene::SceneSpec& s, const Timeline& tl, int w, int h) -> std::unique_ptr<Animation> {
      return std::make_unique<GridAnimation<Traits>>(s, tl, w, h);
    };
  if (!entry.stepped)
    entry.stepped = [](const scene::SceneSpec& s) -> std::unique_ptr<SteppedRun> {
      return std::make_unique<TraitSteppedRun<Traits>>(s);
    };
  if (!entry.pictures)
    entry.pictures = [](const scene::SceneSpec& s, int w, int h) -> std::unique_ptr<SamplePictures> {
      return std::make_unique<TraitPictures<Traits>>(s, w, h);
    };
  registerSystem(std::move(entry));
}

}  // namespace ambient::study
