// What a front-end edits and perturbs in a vortex scene: its parameters, the keys that only set
// the start, the body frame's map to the world, the click that drops a point vortex.
#include "study/parameters.h"
#include "study/perturb.h"
#include "systems/vortex/vortex_parts.h"
#include "systems/vortex/vortex_view.h"

namespace ambient::study {

void vortexParameters(const scene::SceneSpec& spec, std::vector<Parameter>& out) {
  const sim::CylinderParams& b = spec.vortex().body;
  addParameter(out, "body", "body.R", "R", b.R);
  addParameter(out, "body", "body.m", "m", b.m < 0 ? M_PI * b.R * b.R : b.m);
  addParameter(out, "body", "body.u", "u", b.u);
  addParameter(out, "body", "body.v", "v", b.v);
  addParameter(out, "body", "body.spin", "spin", b.spin);
  for (size_t i = 0; i < spec.vortex().vortices.size(); ++i) {
    const std::string g = "vortex " + std::to_string(i + 1), k = "vortex." + std::to_string(i + 1) + ".";
    const sim::PointVortex& v = spec.vortex().vortices[i];
    addParameter(out, g, k + "x", "x", v.x);
    addParameter(out, g, k + "y", "y", v.y);
    addParameter(out, g, k + "kappa", "kappa", v.kappa);
  }
  const sim::NeighbourSpec& n = spec.vortex().neighbour;
  if (n.enabled) {
    addParameter(out, "neighbour", "neighbour.x", "x", n.x);
    addParameter(out, "neighbour", "neighbour.y", "y", n.y);
    addParameter(out, "neighbour", "neighbour.impact_angle", "impact angle", n.impact_angle, 0.002);
    addParameter(out, "neighbour", "neighbour.kappa", "kappa", n.kappa);
  }
  const sim::EjectionSpec& e = spec.vortex().ejection;
  if (e.controller != sim::EjectionController::None) {
    addParameter(out, "ejection", "ejection.interval", "interval", e.interval);
    addParameter(out, "ejection", "ejection.gamma", "gamma", e.gamma);
    addParameter(out, "ejection", "ejection.alpha", "alpha", e.alpha);
    addParameter(out, "ejection", "ejection.kp", "kp", e.kp);
    addParameter(out, "ejection", "ejection.kd", "kd", e.kd);
  }
}

std::vector<std::pair<std::string, std::string>> vortexStartKeys() {
  return {{"body", "x"},      {"body", "y"},      {"body", "theta"},        {"body", "u"},
          {"body", "v"},      {"vortex", "x"},    {"vortex", "y"},          {"vortex", "kappa"},
          {"neighbour", "x"}, {"neighbour", "y"}, {"neighbour", "impact_angle"}, {"neighbour", "kappa"}};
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
