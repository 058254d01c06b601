#pragma once
// An animation turns a scene into frames: it owns the running simulation, the history of its
// samples (viz/history.h) and the view that draws a frame from them (sim + viz, no GL). The
// runner calls frameAt on its simulation thread and hands the frames to the renderer.
#include <memory>

#include "study/timeline.h"
#include "scene/scene_spec.h"
#include "viz/frame.h"

namespace ambient::study {

class Animation {
 public:
  virtual ~Animation() = default;
  // Simulates once over [0, t_last] on the timeline's sample grid to learn the extent of the
  // run (so the camera can stay still). Throws SimulationError.
  virtual void prepare(double t_last) = 0;
  // The picture at t, for any t in [0, t_end] in any order: a later t advances the simulation,
  // keeping every trail sample on the way; an earlier one is drawn from the history (a time
  // between its samples is simulated afresh once). Throws SimulationError naming the time.
  virtual viz::Frame frameAt(double t) = 0;
  // Simulation cost so far, for the benchmark.
  virtual long rhsEvaluations() const = 0;
};

// The animation for the scene's system, drawing at width × height px.
std::unique_ptr<Animation> makeAnimation(const scene::SceneSpec& spec, const Timeline& timeline,
                                         int width, int height);

}  // namespace ambient::study
