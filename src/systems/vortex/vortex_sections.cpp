// [body], [[vortex]], [ejection], [neighbour]: the cylinder in an ideal fluid (thesis Ch. 5).
#include <cmath>
#include <string>

#include "scene/limits.h"
#include "scene/scene_error.h"
#include "scene/sections.h"
#include "scene/system_sections.h"
#include "systems/vortex/vortex_parts.h"

namespace ambient::scene {
namespace {

void readBody(Section& top, sim::CylinderParams& b) {
  Section s = top.table("body");
  b.R = s.number("R", b.R, Range::Positive, kMaxBodyRadius);
  // m defaults to the displaced fluid mass π R² (neutrally buoyant, ρ = 1)
  b.m = s.number("m", M_PI * b.R * b.R, Range::Positive, kMaxBodyMass);
  b.x = s.number("x", b.x, Range::Any, kMaxMagnitude);
  b.y = s.number("y", b.y, Range::Any, kMaxMagnitude);
  b.u = s.number("u", b.u, Range::Any, kMaxMagnitude);
  b.v = s.number("v", b.v, Range::Any, kMaxMagnitude);
  b.theta = s.number("theta", b.theta, Range::Any, kMaxMagnitude);
  b.spin = s.number("spin", b.spin, Range::Any, kMaxMagnitude);
  s.finish();
}

void readVortices(Section& top, const sim::CylinderParams& b, std::vector<sim::PointVortex>& out) {
  // initial vortices must lie outside the body
  for (Section& s : top.tables("vortex")) {
    sim::PointVortex v;
    v.x = s.number("x", 0, Range::Any, kMaxMagnitude);
    v.y = s.number("y", 0, Range::Any, kMaxMagnitude);
    v.kappa = s.number("kappa", 1, Range::Any, kMaxMagnitude);
    s.known({"x", "y"});
    if (std::hypot(v.x - b.x, v.y - b.y) <= b.R)
      s.fail("x", s.label() + " at (" + std::to_string(v.x) + ", " + std::to_string(v.y) +
                      ") lies inside the body (radius " + std::to_string(b.R) + ")");
    s.finish();
    out.push_back(v);
  }
  if (out.size() > size_t(kMaxInitialVortices))
    throw SceneError(top.where("vortex") + ": " + std::to_string(out.size()) +
                     " [[vortex]] entries, more than the " + std::to_string(kMaxInitialVortices) +
                     " a scene may start with");
}

sim::EjectionController controllerFrom(const std::string& name) {
  if (name == "fixed") return sim::EjectionController::Fixed;
  if (name == "schedule") return sim::EjectionController::Schedule;
  if (name == "pd") return sim::EjectionController::Pd;
  if (name == "vector_pd") return sim::EjectionController::VectorPd;
  return sim::EjectionController::None;
}

void readSchedule(Section& s, sim::EjectionSpec& e) {
  // schedule = [{t = 1, gamma = 0.5, alpha = 0}, ...] in increasing t
  for (Section& row : s.tables("schedule")) {
    sim::ScheduledEjection j;
    j.t = row.number("t", 0, Range::NonNegative, kMaxSeconds);
    j.gamma = row.number("gamma", 0, Range::Any, kMaxMagnitude);
    j.alpha = row.number("alpha", 0, Range::Any, kMaxMagnitude);
    row.finish();
    if (!e.schedule.empty() && j.t <= e.schedule.back().t)
      row.fail("t", "schedule times in [ejection] must increase");
    e.schedule.push_back(j);
  }
  if (e.schedule.empty()) s.fail("schedule", "controller = \"schedule\" needs schedule = [{t, gamma, alpha}, ...]");
  if (e.schedule.size() > size_t(kMaxEjections))
    s.fail("schedule", "'schedule' in [ejection] has " + std::to_string(e.schedule.size()) +
                           " ejections, more than the " + std::to_string(kMaxEjections) + " a run may have");
}

void readEjection(Section& top, sim::EjectionSpec& e) {
  Section s = top.table("ejection");
  if (!s.present()) return;
  e.controller = controllerFrom(s.choice("controller", "fixed", {"none", "fixed", "schedule", "pd", "vector_pd"}));
  e.interval = s.number("interval", e.interval, Range::Positive, kMaxSeconds);
  e.first = s.number("first", e.interval, Range::NonNegative, kMaxSeconds);
  e.count = s.integer("count", 1, 0, kMaxEjections);
  e.delta_alpha = s.number("delta_alpha", e.delta_alpha, Range::Positive);
  if (e.delta_alpha >= M_PI / 2) s.fail("delta_alpha", "'delta_alpha' in [ejection] must be below pi/2");
  e.d = s.number("d", e.d, Range::Positive, kMaxMagnitude);
  e.gamma = s.number("gamma", e.gamma, Range::Any, kMaxMagnitude);
  e.alpha = s.number("alpha", e.alpha, Range::Any, kMaxMagnitude);
  e.kp = s.number("kp", e.kp, Range::NonNegative, kMaxMagnitude);
  e.kd = s.number("kd", e.kd, Range::NonNegative, kMaxMagnitude);
  if (s.has("target")) {
    const std::vector<double> t = s.numbers("target", 2, 2, Range::Any, kMaxMagnitude);
    e.target_x = t[0];
    e.target_y = t[1];
  }
  if (e.controller == sim::EjectionController::Schedule) readSchedule(s, e);
  else s.known({"schedule"});
  s.finish();
}

void readNeighbour(Section& top, const sim::CylinderParams& b, sim::NeighbourSpec& n) {
  Section s = top.table("neighbour");
  n.enabled = s.present();
  if (!n.enabled) return;
  n.x = s.number("x", n.x, Range::Any, kMaxMagnitude);
  n.y = s.number("y", n.y, Range::Any, kMaxMagnitude);
  n.impact_angle = s.number("impact_angle", n.impact_angle, Range::Any, kMaxMagnitude);
  n.kappa = s.number("kappa", n.kappa, Range::Any, kMaxMagnitude);
  n.delta_alpha = s.number("delta_alpha", n.delta_alpha, Range::Positive, kMaxMagnitude);
  n.d = s.number("d", n.d, Range::Positive, kMaxMagnitude);
  n.start_free_space = s.choice("start", "free_space", {"free_space", "rest"}) == "free_space";
  if (std::hypot(n.x - b.x, n.y - b.y) < 2 * b.R + n.d)
    s.fail("x", "the neighbour at (" + std::to_string(n.x) + ", " + std::to_string(n.y) +
                    ") overlaps the body: it must be at least 2R + d from the centre");
  s.finish();
}

}  // namespace

void readVortexSystem(Section& top, SceneSpec& spec) {
  sim::VortexSystemSpec& vs = spec.vortex();
  readBody(top, vs.body);
  readVortices(top, vs.body, vs.vortices);
  readEjection(top, vs.ejection);
  readNeighbour(top, vs.body, vs.neighbour);
}

}  // namespace ambient::scene

namespace ambient::scene {

// [view] follow of vortex scenes: "cylinder" (or "cylinder 1", the only one)
std::optional<FollowSpec> readVortexFollow(Section&, const std::string& name, const SceneSpec&) {
  if (name != "cylinder" && name != "cylinder 1") return std::nullopt;
  FollowSpec f;
  f.target = "cylinder";
  return f;
}

}  // namespace ambient::scene

namespace ambient::scene {

// [[event]] kind = "vortex" (a point vortex put in at t) and kind = "ejection" (a pair ejected
// at t; Γ and α default to the scene's [ejection] values)
std::vector<EventKind> vortexEvents() {
  EventKind drop;
  drop.name = "vortex";
  drop.keys = {"t", "x", "y", "gamma"};
  drop.read = [](Section& e, double t, SceneSpec& spec) {
    sim::VortexDrop d;
    d.t = t;
    d.x = e.number("x", 0, Range::Any, kMaxMagnitude);
    d.y = e.number("y", 0, Range::Any, kMaxMagnitude);
    d.gamma = e.number("gamma", 1, Range::Any, kMaxMagnitude);
    spec.vortex().drops.push_back(d);
  };
  EventKind ejection;
  ejection.name = "ejection";
  ejection.keys = {"t", "gamma", "alpha"};
  ejection.read = [](Section& e, double t, SceneSpec& spec) {
    sim::VortexSystemSpec& vs = spec.vortex();
    vs.manual_ejections.push_back({t, e.number("gamma", vs.ejection.gamma, Range::Any, kMaxMagnitude),
                                   e.number("alpha", vs.ejection.alpha, Range::Any, kMaxMagnitude)});
  };
  return {drop, ejection};
}

// the vortices the events add (one a drop, two an ejection) within what a run may add
void checkVortexEvents(Section& top, const SceneSpec& spec) {
  const sim::VortexSystemSpec& vs = spec.vortex();
  const long added = static_cast<long>(vs.drops.size() + 2 * vs.manual_ejections.size());
  if (added > 2L * kMaxEjections)
    throw SceneError(top.where("event") + ": the [[event]]s add " + std::to_string(added) +
                     " vortices, more than the " + std::to_string(2L * kMaxEjections) + " a run may add");
}

}  // namespace ambient::scene
