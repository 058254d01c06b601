// The parameter tables of the two systems.
#include "viewer/parameters.h"

#include <cmath>

namespace ambient::viewer {
namespace {

constexpr const char* kPositive = "> 0";
constexpr const char* kNonNegative = ">= 0";

// appends one number; the widget starts at 0 for limited values
void add(std::vector<Parameter>& out, const std::string& group, const std::string& key,
         const std::string& label, const std::string& unit, const char* limit, double value,
         double speed = 0.01) {
  Parameter p{group, key, label, unit, limit, value, 0, 0, speed};
  if (std::string(limit) == kPositive) p.min = 1e-6, p.max = 1e6;
  if (std::string(limit) == kNonNegative) p.min = 0, p.max = 1e6;
  out.push_back(p);
}

void beanieParameters(const scene::SceneSpec& spec, std::vector<Parameter>& out) {
  const sim::PlatformParams& pl = spec.beanie.platform;
  add(out, "platform", "platform.M", "M", "kg", kPositive, pl.M);
  add(out, "platform", "platform.amplitude", "A", "m", kNonNegative, pl.amplitude);
  add(out, "platform", "platform.omega", "omega", "rad/s", kPositive, pl.omega, 0.005);
  add(out, "platform", "platform.K", "K", "N/m", kNonNegative, pl.K);
  add(out, "platform", "platform.c", "c", "N s/m", kNonNegative, pl.c);
  for (size_t i = 0; i < spec.beanie.beanies.size(); ++i) {
    const std::string g = "beanie " + std::to_string(i + 1), k = "beanie." + std::to_string(i + 1) + ".";
    const sim::BeanieParams& b = spec.beanie.beanies[i];
    const sim::BeanieStart& s = spec.beanie.starts[i];
    add(out, g, k + "m", "m", "kg", kPositive, b.m);
    add(out, g, k + "B", "B", "kg m^2", kPositive, b.B);
    add(out, g, k + "C", "C", "kg m^2", kPositive, b.C);
    add(out, g, k + "a", "a", "m", kNonNegative, b.a);
    add(out, g, k + "k", "k", "N m/rad", kNonNegative, b.k);
    add(out, g, k + "x", "x", "m", "", s.x);
    add(out, g, k + "y", "y", "m", "", s.y);
    add(out, g, k + "theta", "theta", "rad", "", s.theta);
    add(out, g, k + "phi", "phi", "rad", "", s.phi);
    add(out, g, k + "thetad", "thetad", "rad/s", "", s.thetad);
    add(out, g, k + "phid", "phid", "rad/s", "", s.phid);
  }
}

void vortexParameters(const scene::SceneSpec& spec, std::vector<Parameter>& out) {
  const sim::CylinderParams& b = spec.vortex.body;
  add(out, "body", "body.R", "R", "", kPositive, b.R);
  add(out, "body", "body.m", "m", "", kPositive, b.m < 0 ? M_PI * b.R * b.R : b.m);
  add(out, "body", "body.u", "u", "", "", b.u);
  add(out, "body", "body.v", "v", "", "", b.v);
  add(out, "body", "body.spin", "spin", "rad/s", "", b.spin);
  for (size_t i = 0; i < spec.vortex.vortices.size(); ++i) {
    const std::string g = "vortex " + std::to_string(i + 1), k = "vortex." + std::to_string(i + 1) + ".";
    const sim::PointVortex& v = spec.vortex.vortices[i];
    add(out, g, k + "x", "x", "", "", v.x);
    add(out, g, k + "y", "y", "", "", v.y);
    add(out, g, k + "kappa", "kappa", "", "", v.kappa);
  }
  const sim::NeighbourSpec& n = spec.vortex.neighbour;
  if (n.enabled) {
    add(out, "neighbour", "neighbour.x", "x", "", "", n.x);
    add(out, "neighbour", "neighbour.y", "y", "", "", n.y);
    add(out, "neighbour", "neighbour.impact_angle", "impact angle", "rad", "", n.impact_angle, 0.002);
    add(out, "neighbour", "neighbour.kappa", "kappa", "", "", n.kappa);
  }
  const sim::EjectionSpec& e = spec.vortex.ejection;
  if (e.controller != sim::EjectionController::None) {
    add(out, "ejection", "ejection.interval", "interval", "s", kPositive, e.interval);
    add(out, "ejection", "ejection.gamma", "gamma", "", "", e.gamma);
    add(out, "ejection", "ejection.alpha", "alpha", "rad", "", e.alpha);
    add(out, "ejection", "ejection.kp", "kp", "", kNonNegative, e.kp);
    add(out, "ejection", "ejection.kd", "kd", "", kNonNegative, e.kd);
  }
}

}  // namespace

std::vector<Parameter> sceneParameters(const scene::SceneSpec& spec) {
  std::vector<Parameter> out;
  if (spec.system == scene::SystemKind::Vortex) vortexParameters(spec, out);
  else beanieParameters(spec, out);
  add(out, "simulate", "simulate.t_end", "t_end", "s", kPositive, spec.simulate.t_end, 0.1);
  return out;
}

std::vector<Choice> sceneChoices(const scene::SceneSpec& spec) {
  if (spec.system == scene::SystemKind::Vortex) return {};
  const std::vector<std::string> drives = {"free", "servo", "holonomic", "accel", "tethered"};
  return {{"platform", "platform.drive", "drive", drives, static_cast<int>(spec.beanie.platform.drive)}};
}

}  // namespace ambient::viewer
