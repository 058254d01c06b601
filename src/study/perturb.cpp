// Perturbations as [[event]]s (perturb.h): the generic part, and the built-in systems' targets.
#include "study/perturb.h"

#include <charconv>
#include <cmath>

#include "scene/system_sections.h"
#include "study/builtin_systems.h"
#include "study/builtin_traits.h"
#include "study/system.h"

namespace ambient::study {
namespace {

std::string number(double v) { return tomlNumber(v); }

template <class Sample>
const Sample& stateOf(const RunSample& s) {
  return *static_cast<const Sample*>(s.state.get());
}

}  // namespace

std::string tomlNumber(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, r.ptr);
  // TOML wants a float to look like one ("2" would read as an integer)
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::vector<std::string> eventKinds(const scene::SceneSpec& spec) {
  std::vector<std::string> out;
  for (const scene::EventKind& k : systemOf(spec).sections.events) out.push_back(k.name);
  return out;
}

bool takesEvent(const scene::SceneSpec& spec, const std::string& kind) {
  for (const std::string& k : eventKinds(spec))
    if (k == kind) return true;
  return false;
}

std::vector<GrabTarget> grabTargets(const scene::SceneSpec& spec, const RunSample& sample) {
  const Perturbing& p = systemOf(spec).perturb;
  if (!p.targets || !sample.state) return {};
  return p.targets(spec, sample);
}

const GrabTarget* grabbed(const std::vector<GrabTarget>& targets, double x, double y) {
  // the nearest target within its radius, else one that takes anywhere
  const GrabTarget* best = nullptr;
  double best_d = INFINITY;
  for (const GrabTarget& t : targets) {
    const double d = std::hypot(x - t.x, y - t.y);
    if (t.radius > 0 && d <= t.radius && d < best_d) best = &t, best_d = d;
  }
  if (best) return best;
  for (const GrabTarget& t : targets)
    if (t.radius == 0) return &t;
  return nullptr;
}

std::array<double, 2> viewToWorld(const scene::SceneSpec& spec, const RunSample& sample, double x, double y) {
  const Perturbing& p = systemOf(spec).perturb;
  if (!p.to_world || !sample.state) return {x, y};
  return p.to_world(spec, sample, x, y);
}

std::array<double, 2> ejectionDefaults(const scene::SceneSpec& spec) {
  const Perturbing& p = systemOf(spec).perturb;
  return p.ejection ? p.ejection(spec) : std::array<double, 2>{1, 0};
}

std::string forceEvent(const GrabTarget& target, double t, double duration, double fx, double fy) {
  return "{kind = \"force\", " + target.keys + ", t = " + number(t) + ", duration = " + number(duration) +
         ", fx = " + number(fx) + ", fy = " + number(fy) + "}";
}

bool takesDrop(const scene::SceneSpec& spec) {
  const std::string& kind = systemOf(spec).perturb.drop;
  return !kind.empty() && takesEvent(spec, kind);
}

std::string dropName(const scene::SceneSpec& spec) { return systemOf(spec).perturb.drop_name; }

std::string dropEvent(const scene::SceneSpec& spec, double t, double x, double y, double gamma) {
  return "{kind = \"" + systemOf(spec).perturb.drop + "\", t = " + number(t) + ", x = " + number(x) + ", y = " + number(y) +
         ", gamma = " + number(gamma) + "}";
}

std::string ejectionEvent(double t, double gamma, double alpha) {
  return "{kind = \"ejection\", t = " + number(t) + ", gamma = " + number(gamma) + ", alpha = " + number(alpha) + "}";
}

// --- the built-in systems

Perturbing beaniePerturbing() {
  // the beanies (grabbed within their size), and the platform anywhere else when it is free
  // to move; the platform frame of the view is the world shifted by the platform's position
  Perturbing p;
  p.targets = [](const scene::SceneSpec& spec, const RunSample& s) {
    const viz::BeanieSample& b = stateOf<viz::BeanieSample>(s);
    const bool platform_frame = spec.view.frame == "platform";
    const Eigen::Vector2d o = platform_frame ? Eigen::Vector2d(0, 0) : b.platform;
    double size = 0;
    for (const sim::BeanieParams& m : spec.beanie().beanies) size = std::max(size, m.a);
    if (size <= 0) size = 1;
    std::vector<GrabTarget> out;
    for (size_t i = 0; i < b.beanies.size(); ++i)
      out.push_back({"beanie " + std::to_string(i + 1), "target = \"beanie\", beanie = " + std::to_string(i + 1),
                     o.x() + b.beanies[i].x, o.y() + b.beanies[i].y, 1.2 * size});
    const sim::PlatformDrive d = spec.beanie().platform.drive;
    if (d == sim::PlatformDrive::Free || d == sim::PlatformDrive::Tethered)
      out.push_back({"platform", "target = \"platform\"", o.x(), o.y(), 0});
    return out;
  };
  p.to_world = [](const scene::SceneSpec& spec, const RunSample& s, double x, double y) {
    const viz::BeanieSample& b = stateOf<viz::BeanieSample>(s);
    if (spec.view.frame != "platform") return std::array<double, 2>{x, y};
    return std::array<double, 2>{x + b.platform.x(), y + b.platform.y()};
  };
  return p;
}

Perturbing vortexPerturbing() {
  // nothing to grab; the body frame of the view translates with the body
  Perturbing p;
  p.to_world = [](const scene::SceneSpec& spec, const RunSample& s, double x, double y) {
    const viz::VortexSample& v = stateOf<viz::VortexSample>(s);
    if (spec.view.frame != "body") return std::array<double, 2>{x, y};
    return std::array<double, 2>{x + v.state.centre().real(), y + v.state.centre().imag()};
  };
  p.drop = "vortex";  // a point vortex put into the fluid
  p.drop_name = "point vortex";
  p.ejection = [](const scene::SceneSpec& spec) {
    return std::array<double, 2>{spec.vortex().ejection.gamma, spec.vortex().ejection.alpha};
  };
  return p;
}

}  // namespace ambient::study
