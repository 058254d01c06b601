// Perturbations as [[event]]s (perturb.h), of any system through its Perturbing part.
#include "study/perturb.h"

#include <charconv>
#include <cmath>

#include "scene/system_sections.h"
#include "study/system.h"

namespace ambient::study {
namespace {

std::string number(double v) { return tomlNumber(v); }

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

}  // namespace ambient::study
