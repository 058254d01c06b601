#pragma once
// The scene_events fuzz target's body, shared with the regression test: a scene (the scene
// target's format, scene_input.h: TOML plus "#set " lines, where "event+={...}" appends events)
// loaded, and when it loads with events, run through them as `simulate` would, within a budget
// (few steps, few vortices), so the events' reading and their application in the models are
// both fed. A clean SceneError or a failed run (status().ok false) is fine; anything else is a bug.
#include <algorithm>
#include <string_view>

#include "scene/load_scene.h"
#include "scene_input.h"
#include "sim/beanie_system.h"
#include "sim/vortex_system.h"

namespace ambient::fuzz {

// the run's budget: a fuzz input must finish well under the 1 s timeout even instrumented on a
// busy machine (3000 steps of a long run took 0.7 s: the first 10-minute run's only "timeout"),
// so a few hundred steps, up to 1 s after the last event
constexpr long kEventRunSteps = 400;
constexpr size_t kEventRunVortices = 40;

inline void runSceneEvents(std::string_view bytes) {
  const SceneInput in = splitSceneInput(bytes);
  scene::SceneSpec spec;
  try {
    spec = scene::SceneDocument::fromText("fuzz.toml", in.toml).spec(in.overrides);
  } catch (const scene::SceneError&) {
    return;
  }
  sim::IntegratorOptions o = spec.simulate.integrator();
  o.max_steps = kEventRunSteps;
  double t_end = 0;  // the last event's end, + 1 s, within the run
  if (spec.system == "beanie")
    for (const sim::ForceEvent& f : spec.beanie().forces) t_end = std::max(t_end, f.t + f.duration);
  if (spec.system == "vortex") {
    for (const sim::VortexDrop& d : spec.vortex().drops) t_end = std::max(t_end, d.t);
    for (const sim::ScheduledEjection& e : spec.vortex().manual_ejections) t_end = std::max(t_end, e.t);
  }
  t_end = std::min(spec.simulate.t_end, t_end + 1);
  if (spec.system == "beanie") {
    if (spec.beanie().forces.empty()) return;
    sim::BeanieRun run(spec.beanie(), o);
    // samples at every force switch and between them, then the end
    for (const sim::ForceEvent& f : spec.beanie().forces)
      for (double t : {f.t, f.t + 0.5 * f.duration})
        if (t >= run.time() && !run.advanceTo(t)) return;
    (void)run.advanceTo(t_end);
  } else if (spec.system == "vortex") {
    const sim::VortexSystemSpec& v = spec.vortex();
    if (v.drops.empty() && v.manual_ejections.empty()) return;
    const size_t ejections = v.ejection.controller == sim::EjectionController::None ? 0 : size_t(v.ejection.count) + v.ejection.schedule.size();
    if (v.vortices.size() + v.drops.size() + 2 * (v.manual_ejections.size() + ejections) > kEventRunVortices) return;
    sim::VortexRun run(v, o);
    (void)run.advanceTo(t_end);
  }
}

}  // namespace ambient::fuzz
