#pragma once
// The session's thin adapter onto the systems: how one run is stepped on the simulation thread,
// what one instant of it keeps (a Sample), and how a picture is built from the history of
// samples at any sample in any order (the views draw from (history, t)). One entry per system,
// by its registered name; everything else in the viewer goes through this file.
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "scene/scene_spec.h"
#include "study/timeline.h"
#include "viz/beanie_view.h"
#include "viz/frame.h"
#include "viz/vortex_view.h"

namespace ambient::viewer {

using Timeline = study::Timeline;

// one instant of a run, plain data (crosses from the simulation thread to the UI)
using Sample = std::variant<viz::BeanieSample, viz::VortexSample>;

double sampleTime(const Sample& s);

// the region a run visits (the "fit" camera of the views frames all of it)
struct RunExtents {
  viz::BeanieExtents beanie;
  viz::VortexExtents vortex;
  void add(const Sample& s);
};

// One simulation of the scene's system, stepped to increasing times.
class Stepper {
 public:
  virtual ~Stepper() = default;
  // Advances to t (non-decreasing); false on failure, then error() says when and why.
  virtual bool advanceTo(double t) = 0;
  virtual Sample sample() const = 0;  // at the last time advanced to
  virtual std::string error() const = 0;
  virtual long rhsEvaluations() const = 0;
  virtual double stepSize() const = 0;  // s, the integrator's last accepted step
  // Continues from the state at the last time advanced to with `spec`'s parameters (a branch);
  // false, and nothing changed, when the system or the change does not allow it.
  virtual bool continueWith(const scene::SceneSpec& spec) = 0;
};

// Pictures of a run from its history, width × height px: the frame at sample k shows the
// trails of samples 0..k, exactly what `ambient render --at t` draws at t = sample k's time.
class Picture {
 public:
  virtual ~Picture() = default;
  // The frame at samples[k] (k < samples.size()); samples only ever grow between calls.
  virtual viz::Frame frame(const std::vector<Sample>& samples, long k, const RunExtents& extents) = 0;
  virtual int width() const = 0;
  virtual int height() const = 0;
};

// The stepper and pictures of spec.system. Throw std::runtime_error for a system the viewer
// has no entry for.
std::unique_ptr<Stepper> makeStepper(const scene::SceneSpec& spec);
std::unique_ptr<Picture> makePicture(const scene::SceneSpec& spec, int width, int height);

// The diagnostics columns of a run (the names of `ambient simulate --csv`) and one row of them.
std::vector<std::string> diagnosticColumns(const scene::SceneSpec& spec);
void diagnosticRow(const Sample& s, std::vector<double>& row);

}  // namespace ambient::viewer
