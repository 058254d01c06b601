#pragma once
// What an interactive front-end needs to perturb a run as the scene's [[event]]s record it:
// which event kinds the scene takes, what a pointer can grab in the picture (the bodies a force
// pushes, where they are at a sample), how a point of the picture maps to the world, and the
// events themselves as the inline tables `--set event+={...}` appends. Each system gives its
// part in its registration (system.h); the viewer names no system.
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "scene/scene_spec.h"
#include "study/stepped_run.h"

namespace ambient::study {

// a body a force can grab at one sample
struct GrabTarget {
  std::string label;     // "beanie 2", "platform"
  std::string keys;      // its [[event]] target keys, TOML: target = "beanie", beanie = 2
  double x = 0, y = 0;   // where its centre is, in the view frame (the picture's world rect), m
  double radius = 0;     // grabbed within this distance, m; 0: anywhere no other target takes
};

// a system's perturbation part (SystemEntry::perturb); empty functions: nothing to grab, the
// view frame is the world, no ejection defaults
struct Perturbing {
  std::function<std::vector<GrabTarget>(const scene::SceneSpec&, const RunSample&)> targets;
  std::function<std::array<double, 2>(const scene::SceneSpec&, const RunSample&, double x, double y)> to_world;
  std::function<std::array<double, 2>(const scene::SceneSpec&)> ejection;  // its Γ (m²/s), α (rad)
  // the [[event]] kind a click in the picture records at the clicked world point (keys t, x,
  // y, gamma), and how the front-end names it to its user; "": a click records nothing
  std::string drop;
  std::string drop_name;
};

// the system's own sample behind a RunSample (stepped_run.h), for its Perturbing functions
template <class Sample>
const Sample& stateOf(const RunSample& s) {
  return *static_cast<const Sample*>(s.state.get());
}

// the [[event]] kinds a front-end records, and how it names them to its user
inline const std::string kPushEvent = "force";      // a force on a body over an interval
inline const std::string kEjectEvent = "ejection";  // a pair ejected

// the [[event]] kinds spec's system takes (SystemSections::events)
std::vector<std::string> eventKinds(const scene::SceneSpec& spec);
bool takesEvent(const scene::SceneSpec& spec, const std::string& kind);
// the targets at a sample in the order they are tried (empty: none), and the one a pointer at
// (x, y) of the view frame grabs (nullptr: none)
std::vector<GrabTarget> grabTargets(const scene::SceneSpec& spec, const RunSample& sample);
const GrabTarget* grabbed(const std::vector<GrabTarget>& targets, double x, double y);
// a point of the view frame at a sample, in the world frame
std::array<double, 2> viewToWorld(const scene::SceneSpec& spec, const RunSample& sample, double x, double y);
// the scene's current ejection strength Γ and angle α ({1, 0} when it has none)
std::array<double, 2> ejectionDefaults(const scene::SceneSpec& spec);

// a number as the shortest text that reads back as the same double, always a TOML float
// ("1.2", "2.0", "1e-09")
std::string tomlNumber(double v);

// the events, as inline tables for `event+=`; times and values are written so that they read
// back as the same doubles
std::string forceEvent(const GrabTarget& target, double t, double duration, double fx, double fy);
// the system's drop (Perturbing::drop) at (x, y) of the world with strength gamma; takesDrop:
// whether it has one; dropName: its name for the user
std::string dropEvent(const scene::SceneSpec& spec, double t, double x, double y, double gamma);
bool takesDrop(const scene::SceneSpec& spec);
std::string dropName(const scene::SceneSpec& spec);
std::string ejectionEvent(double t, double gamma, double alpha);

}  // namespace ambient::study
