// The parameter tables of the built-in systems, and the lists of any registered one.
#include "study/parameters.h"

#include <cmath>
#include <cstdlib>
#include <utility>

#include "scene/scene_keys.h"
#include "study/builtin_systems.h"
#include "study/system.h"

namespace ambient::study {
namespace {

// the key's section as the validator's table names it: "beanie.2.m" -> ("beanie", "m")
std::pair<std::string, std::string> tableKey(const std::string& key) {
  const size_t first = key.find('.'), last = key.rfind('.');
  return {key.substr(0, first), key.substr(last + 1)};
}

// the widget's range from the table's limits: "lo … hi", "> 0, ≤ hi", "> 0" or "≥ 0" (up to 1e9)
void widgetRange(Parameter& p) {
  const std::string& l = p.limit;
  const std::string dots = " \u2026 ", at_most = "> 0, \u2264 ";
  if (const size_t d = l.find(dots); d != std::string::npos) {
    p.min = std::strtod(l.c_str(), nullptr);
    p.max = std::strtod(l.c_str() + d + dots.size(), nullptr);
  } else if (l.rfind(at_most, 0) == 0) {
    p.min = 1e-9, p.max = std::strtod(l.c_str() + at_most.size(), nullptr);
  } else if (l == "> 0") {
    p.min = 1e-9, p.max = 1e9;
  } else if (l.rfind("\u2265 0", 0) == 0) {
    p.min = 0, p.max = 1e9;
  }
}

// appends one number with its unit and limits from the validator's key table (scene_keys.h);
// the widget's range follows the limit
void add(std::vector<Parameter>& out, const std::string& group, const std::string& key,
         const std::string& label, double value, double speed = 0.01) {
  Parameter p{group, key, label, "", "", value, 0, 0, speed};
  const auto [section, name] = tableKey(key);
  for (const scene::KeyInfo& k : scene::sceneKeys())
    if (k.section == section && k.key == name) {
      p.unit = std::string(k.unit);
      p.limit = std::string(k.limits);
    }
  widgetRange(p);
  out.push_back(p);
}

}  // namespace

void beanieParameters(const scene::SceneSpec& spec, std::vector<Parameter>& out) {
  const sim::PlatformParams& pl = spec.beanie().platform;
  add(out, "platform", "platform.M", "M", pl.M);
  add(out, "platform", "platform.amplitude", "A", pl.amplitude);
  add(out, "platform", "platform.omega", "omega", pl.omega, 0.005);
  add(out, "platform", "platform.K", "K", pl.K);
  add(out, "platform", "platform.c", "c", pl.c);
  for (size_t i = 0; i < spec.beanie().beanies.size(); ++i) {
    const std::string g = "beanie " + std::to_string(i + 1), k = "beanie." + std::to_string(i + 1) + ".";
    const sim::BeanieParams& b = spec.beanie().beanies[i];
    const sim::BeanieStart& s = spec.beanie().starts[i];
    add(out, g, k + "m", "m", b.m);
    add(out, g, k + "B", "B", b.B);
    add(out, g, k + "C", "C", b.C);
    add(out, g, k + "a", "a", b.a);
    add(out, g, k + "k", "k", b.k);
    add(out, g, k + "x", "x", s.x);
    add(out, g, k + "y", "y", s.y);
    add(out, g, k + "theta", "theta", s.theta);
    add(out, g, k + "phi", "phi", s.phi);
    add(out, g, k + "thetad", "thetad", s.thetad);
    add(out, g, k + "phid", "phid", s.phid);
  }
}

void vortexParameters(const scene::SceneSpec& spec, std::vector<Parameter>& out) {
  const sim::CylinderParams& b = spec.vortex().body;
  add(out, "body", "body.R", "R", b.R);
  add(out, "body", "body.m", "m", b.m < 0 ? M_PI * b.R * b.R : b.m);
  add(out, "body", "body.u", "u", b.u);
  add(out, "body", "body.v", "v", b.v);
  add(out, "body", "body.spin", "spin", b.spin);
  for (size_t i = 0; i < spec.vortex().vortices.size(); ++i) {
    const std::string g = "vortex " + std::to_string(i + 1), k = "vortex." + std::to_string(i + 1) + ".";
    const sim::PointVortex& v = spec.vortex().vortices[i];
    add(out, g, k + "x", "x", v.x);
    add(out, g, k + "y", "y", v.y);
    add(out, g, k + "kappa", "kappa", v.kappa);
  }
  const sim::NeighbourSpec& n = spec.vortex().neighbour;
  if (n.enabled) {
    add(out, "neighbour", "neighbour.x", "x", n.x);
    add(out, "neighbour", "neighbour.y", "y", n.y);
    add(out, "neighbour", "neighbour.impact_angle", "impact angle", n.impact_angle, 0.002);
    add(out, "neighbour", "neighbour.kappa", "kappa", n.kappa);
  }
  const sim::EjectionSpec& e = spec.vortex().ejection;
  if (e.controller != sim::EjectionController::None) {
    add(out, "ejection", "ejection.interval", "interval", e.interval);
    add(out, "ejection", "ejection.gamma", "gamma", e.gamma);
    add(out, "ejection", "ejection.alpha", "alpha", e.alpha);
    add(out, "ejection", "ejection.kp", "kp", e.kp);
    add(out, "ejection", "ejection.kd", "kd", e.kd);
  }
}

std::vector<Parameter> sceneParameters(const scene::SceneSpec& spec) {
  // the table the scene's system registered (none: only the run's length)
  std::vector<Parameter> out;
  if (const SystemEntry& e = systemOf(spec); e.parameters) e.parameters(spec, out);
  add(out, "simulate", "simulate.t_end", "t_end", spec.simulate.t_end, 0.1);
  return out;
}

std::vector<std::pair<std::string, std::string>> beanieStartKeys() {
  return {{"beanie", "x"},   {"beanie", "y"},      {"beanie", "theta"}, {"beanie", "phi"},
          {"beanie", "xd"},  {"beanie", "yd"},     {"beanie", "thetad"}, {"beanie", "phid"},
          {"platform", "x"}, {"platform", "y"},    {"platform", "xd"},  {"platform", "yd"}};
}

std::vector<std::pair<std::string, std::string>> vortexStartKeys() {
  return {{"body", "x"},      {"body", "y"},      {"body", "theta"},        {"body", "u"},
          {"body", "v"},      {"vortex", "x"},    {"vortex", "y"},          {"vortex", "kappa"},
          {"neighbour", "x"}, {"neighbour", "y"}, {"neighbour", "impact_angle"}, {"neighbour", "kappa"}};
}

std::vector<Choice> beanieChoices(const scene::SceneSpec& spec) {
  const std::vector<std::string> drives = {"free", "servo", "holonomic", "accel", "tethered"};
  return {{"platform", "platform.drive", "drive", drives, static_cast<int>(spec.beanie().platform.drive)}};
}

std::vector<Choice> sceneChoices(const scene::SceneSpec& spec) {
  const SystemEntry& e = systemOf(spec);
  return e.choices ? e.choices(spec) : std::vector<Choice>{};
}

bool setsInitialState(const scene::SceneSpec& spec, const std::string& key) {
  // the (section, key) of the start keys the scene's system registered
  const auto section_key = tableKey(key);
  for (const auto& k : systemOf(spec).start_keys)
    if (k == section_key) return true;
  return false;
}

std::string defaultPlotColumn(const scene::SceneSpec& spec) { return systemOf(spec).plot_column; }

}  // namespace ambient::study
