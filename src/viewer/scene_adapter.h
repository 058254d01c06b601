#pragma once
// The session's thin adapter onto the systems: how one run is stepped, what one instant of it
// keeps (a Sample), and how a picture is built from the history of samples for any sample
// index in any order. Everything else in the viewer goes through this file, so that a change
// of the lower layers' interfaces (a system registry, history-based animations) stays here.
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "app/timeline.h"  // header only; moves with the orchestration out of app/
#include "scene/scene_spec.h"
#include "sim/vortex_system.h"
#include "viz/beanie_view.h"
#include "viz/frame.h"
#include "viz/vortex_view.h"

namespace ambient::viewer {

using Timeline = app::Timeline;

// one instant of a vortex run
struct VortexSample {
  double t = 0;  // s
  sim::VortexState state;
};

// one instant of a run, plain data (crosses from the simulation thread to the UI)
using Sample = std::variant<viz::BeanieSample, VortexSample>;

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
  explicit Stepper(const scene::SceneSpec& spec);
  ~Stepper();
  // Advances to t (non-decreasing); false on failure, then error() says when and why.
  bool advanceTo(double t);
  Sample sample() const;  // at the last time advanced to
  std::string error() const;
  long rhsEvaluations() const;

 private:
  std::unique_ptr<sim::BeanieRun> beanie_;
  std::unique_ptr<sim::VortexRun> vortex_;
};

// Pictures of a run from its history, `width` × `height` px: the frame at sample k shows the
// trails of samples 0..k, exactly what `ambient render --at t` draws at t = sample k's time.
class Picture {
 public:
  Picture(const scene::SceneSpec& spec, int width, int height);
  ~Picture();
  Picture(const Picture&) = delete;
  Picture& operator=(const Picture&) = delete;

  // The frame at samples[k] (k < samples.size()). Forward moves replay only the new samples
  // into the view; a move back starts the view again (a few ms for thousands of samples).
  viz::Frame frame(const std::vector<Sample>& samples, long k, const RunExtents& extents);

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  void restart();

  scene::SceneSpec spec_;  // owned: the views keep a reference to it
  int width_, height_;
  std::unique_ptr<viz::BeanieView> beanie_;
  std::unique_ptr<viz::VortexView> vortex_;
  long recorded_ = 0;  // samples [0, recorded_) are in the view
};

// The diagnostics columns of a run (the names of `ambient simulate --csv`) and one row of them.
std::vector<std::string> diagnosticColumns(const scene::SceneSpec& spec);
void diagnosticRow(const Sample& s, std::vector<double>& row);

}  // namespace ambient::viewer
