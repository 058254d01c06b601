#pragma once
// A run stepped to increasing times that yields plain-data samples, and the pictures of such a
// run drawn from its history at any sample in any order: what an interactive front-end (the
// viewer) needs of a system. Every system has both through its registration (system.h): the
// built-in ones their own, any other one a default made of its sampler and its animation.
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "scene/scene_spec.h"
#include "viz/frame.h"

namespace ambient::study {

// one instant of a run, plain data (it may cross threads)
struct RunSample {
  double t = 0;                        // s
  std::vector<double> row;             // the sampler's columns at t (sampleColumns), its row
  std::shared_ptr<const void> state;   // what the system's pictures draw from (its own type)
};

// One simulation of the scene's system, stepped to increasing times.
class SteppedRun {
 public:
  virtual ~SteppedRun() = default;
  // Advances to t (non-decreasing); false on failure, then failure() says when and why.
  virtual bool advanceTo(double t) = 0;
  virtual RunSample sample() const = 0;  // at the last time advanced to
  virtual std::string failure() const = 0;
  virtual long rhsEvaluations() const = 0;
  // s, the integrator's last accepted step (NaN: the system does not say)
  virtual double stepSize() const { return std::numeric_limits<double>::quiet_NaN(); }
  // Continues from the state at the last time advanced to with `spec`'s parameters (a branch);
  // false, and nothing changed, when the system or the change does not allow it (the default).
  virtual bool continueWith(const scene::SceneSpec& spec) {
    (void)spec;
    return false;
  }
};

// Pictures of a run from its history, width × height px: the frame at sample k shows the
// trails of samples 0..k in the camera that frames every sample given so far, which is what
// `ambient render --at t` draws at t = sample k's time once the samples reach t_end.
class SamplePictures {
 public:
  virtual ~SamplePictures() = default;
  // The frame at samples[k] (k < samples.size()); samples only ever grow between calls, and
  // come from one run of the scene the pictures were made for.
  virtual viz::Frame frame(const std::vector<RunSample>& samples, long k) = 0;
  virtual int width() const = 0;
  virtual int height() const = 0;
};

// the stepped run and the pictures of spec.system (system.h); UsageError for an unknown system
std::unique_ptr<SteppedRun> makeSteppedRun(const scene::SceneSpec& spec);
std::unique_ptr<SamplePictures> makeSamplePictures(const scene::SceneSpec& spec, int width, int height);
// the names of RunSample::row: the columns of `ambient simulate --csv` for this scene
std::vector<std::string> sampleColumns(const scene::SceneSpec& spec);

}  // namespace ambient::study
