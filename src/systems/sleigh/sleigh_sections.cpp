// [sleigh] and the sleigh's [[event]] kind = "force": the scene's side of the Chaplygin sleigh.
#include "scene/limits.h"
#include "scene/system_sections.h"
#include "systems/sleigh/sleigh_parts.h"

namespace ambient::sleigh {

std::vector<scene::KeyInfo> sleighKeys() {
  using T = scene::KeyType;
  return {{"sleigh", "m", T::Number, "1", "kg", "> 0, ≤ 1e6", "mass"},
          {"sleigh", "I", T::Number, "0.1", "kg m²", "> 0, ≤ 1e6", "moment of inertia about the centre of mass"},
          {"sleigh", "b", T::Number, "0.5", "m", "0 … 1e6", "centre of mass ahead of the knife edge"},
          {"sleigh", "v0", T::Number, "0.2", "m/s", "-1e6 … 1e6", "initial speed along the heading"},
          {"sleigh", "omega0", T::Number, "2", "rad/s", "-1e6 … 1e6", "initial turning rate"},
          {"sleigh", "theta0", T::Number, "0", "rad", "-1e6 … 1e6", "initial heading"}};
}

void readSleigh(scene::Section& top, scene::SceneSpec& spec) {
  using scene::Range;
  scene::Section s = top.table("sleigh");
  SleighSpec p;
  p.m = s.number("m", p.m, Range::Positive, scene::kMaxMagnitude);
  p.I = s.number("I", p.I, Range::Positive, scene::kMaxMagnitude);
  p.b = s.number("b", p.b, Range::NonNegative, scene::kMaxMagnitude);
  p.v0 = s.number("v0", p.v0, Range::Any, scene::kMaxMagnitude);
  p.omega0 = s.number("omega0", p.omega0, Range::Any, scene::kMaxMagnitude);
  p.theta0 = s.number("theta0", p.theta0, Range::Any, scene::kMaxMagnitude);
  s.finish();
  spec.model = p;
}

std::vector<scene::EventKind> sleighEvents() {
  // a push on the centre of mass, world frame (the same keys as a beanie scene's force, less
  // its target)
  scene::EventKind push;
  push.name = "force";
  push.keys = {"t", "duration", "fx", "fy"};
  push.read = [](scene::Section& e, double t, scene::SceneSpec& spec) {
    using scene::Range;
    Push p;
    p.t = t;
    p.duration = scene::requiredEventNumber(e, "duration", Range::Positive, "force");
    if (p.t + p.duration > spec.simulate.t_end)
      e.fail("duration", e.label() + ": the force lasts until " + scene::eventSeconds(p.t + p.duration) +
                             ", after the end of the run ([simulate] t_end = " +
                             scene::eventSeconds(spec.simulate.t_end) + ")");
    p.fx = e.number("fx", 0, Range::Any, scene::kMaxMagnitude);
    p.fy = e.number("fy", 0, Range::Any, scene::kMaxMagnitude);
    spec.modelAs<SleighSpec>().pushes.push_back(p);
  };
  return {push};
}

}  // namespace ambient::sleigh
