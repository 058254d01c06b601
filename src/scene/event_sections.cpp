// [[event]]: timed perturbations of a run (forces over an interval, vortices put in, manual
// ejections), read once [simulate] is known so that every time can be checked against the run.
// Which kinds a system takes is part of its registration (SystemSections::event_kinds).
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "scene/limits.h"
#include "scene/sections.h"
#include "scene/system_sections.h"

namespace ambient::scene {
namespace {

const std::vector<std::string> kKinds = {"force", "vortex", "ejection"};
const std::vector<std::string> kTargets = {"platform", "beanie"};

// the keys of each kind, besides kind itself
const std::vector<std::string>& keysOf(const std::string& kind) {
  static const std::vector<std::string> force = {"t", "duration", "target", "beanie", "fx", "fy"};
  static const std::vector<std::string> vortex = {"t", "x", "y", "gamma"};
  static const std::vector<std::string> ejection = {"t", "gamma", "alpha"};
  return kind == "force" ? force : kind == "vortex" ? vortex : ejection;
}

std::string seconds(double t) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%g s", t);
  return buf;
}

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

// a required number
double required(Section& e, const std::string& key, Range range, const std::string& kind) {
  const std::optional<double> v = e.optionalNumber(key, range);
  if (!v) e.fail(key, e.label() + ": a kind = \"" + kind + "\" event needs '" + key + "'");
  return *v;
}

// refuses a key of another kind, and marks the rest known (the table's check: every key asked)
void onlyKeysOf(Section& e, const std::string& kind) {
  const std::vector<std::string>& mine = keysOf(kind);
  for (const std::string& other : kKinds)
    for (const std::string& key : keysOf(other)) {
      if (std::find(mine.begin(), mine.end(), key) != mine.end()) continue;
      if (e.has(key))
        e.fail(key, e.label() + ": '" + key + "' is not a key of kind = \"" + kind + "\" events (they take " +
                        joined(mine) + ")");
    }
}

void readForce(Section& e, double t, SceneSpec& spec) {
  sim::BeanieSystemSpec& bs = spec.beanie();
  sim::ForceEvent f;
  f.t = t;
  f.duration = required(e, "duration", Range::Positive, "force");
  if (f.t + f.duration > spec.simulate.t_end)
    e.fail("duration", e.label() + ": the force lasts until " + seconds(f.t + f.duration) +
                           ", after the end of the run ([simulate] t_end = " + seconds(spec.simulate.t_end) + ")");
  const std::string target = e.choice("target", "platform", kTargets);
  const int n = static_cast<int>(bs.beanies.size());
  if (target == "beanie") {
    f.beanie = e.integer("beanie", 1, 1, n) - 1;
  } else {
    if (e.has("beanie")) e.fail("beanie", e.label() + ": 'beanie' is for target = \"beanie\"");
    const sim::PlatformDrive d = bs.platform.drive;
    if (d != sim::PlatformDrive::Free && d != sim::PlatformDrive::Tethered)
      e.fail("target", e.label() + ": a force on the platform needs [platform] drive = \"free\" or \"tethered\" "
                                   "(a driven platform's motion is prescribed)");
  }
  f.fx = e.number("fx", 0, Range::Any, kMaxMagnitude);
  f.fy = e.number("fy", 0, Range::Any, kMaxMagnitude);
  bs.forces.push_back(f);
}

void readVortexDrop(Section& e, double t, SceneSpec& spec) {
  sim::VortexDrop d;
  d.t = t;
  d.x = e.number("x", 0, Range::Any, kMaxMagnitude);
  d.y = e.number("y", 0, Range::Any, kMaxMagnitude);
  d.gamma = e.number("gamma", 1, Range::Any, kMaxMagnitude);
  spec.vortex().drops.push_back(d);
}

void readManualEjection(Section& e, double t, SceneSpec& spec) {
  // Γ and α default to the scene's [ejection] values
  sim::VortexSystemSpec& vs = spec.vortex();
  vs.manual_ejections.push_back({t, e.number("gamma", vs.ejection.gamma, Range::Any, kMaxMagnitude),
                                 e.number("alpha", vs.ejection.alpha, Range::Any, kMaxMagnitude)});
}

}  // namespace

void readEvents(Section& top, SceneSpec& spec) {
  std::vector<Section> events = top.tables("event");
  if (events.empty()) return;
  const std::vector<std::string>& fits = system(spec).event_kinds;
  if (events.size() > size_t(kMaxEvents))
    throw SceneError(top.where("event") + ": " + std::to_string(events.size()) + " [[event]] entries, more than the " +
                     std::to_string(kMaxEvents) + " a scene may have");
  long vortices_added = 0;
  for (Section& e : events) {
    if (!e.has("kind")) e.fail("kind", e.label() + ": needs kind = " + joined(kKinds));
    const std::string kind = e.choice("kind", "force", kKinds);
    if (std::find(fits.begin(), fits.end(), kind) == fits.end())
      e.fail("kind", e.label() + ": kind = \"" + kind + "\" does not fit a " + spec.system + " scene" +
                         (fits.empty() ? " (it takes no events)" : " (its events: " + joined(fits) + ")"));
    onlyKeysOf(e, kind);
    const double t = required(e, "t", Range::NonNegative, kind);
    if (t > spec.simulate.t_end)
      e.fail("t", e.label() + ": t = " + seconds(t) + " is after the end of the run ([simulate] t_end = " +
                      seconds(spec.simulate.t_end) + ")");
    if (kind == "force") readForce(e, t, spec);
    else if (kind == "vortex") readVortexDrop(e, t, spec), ++vortices_added;
    else readManualEjection(e, t, spec), vortices_added += 2;
    e.known({"t", "duration", "target", "beanie", "fx", "fy", "x", "y", "gamma", "alpha"});
    e.finish();
  }
  if (vortices_added > 2L * kMaxEjections)
    throw SceneError(top.where("event") + ": the [[event]]s add " + std::to_string(vortices_added) +
                     " vortices, more than the " + std::to_string(2L * kMaxEjections) + " a run may add");
}

}  // namespace ambient::scene
