// What a front-end edits and perturbs in a beanie scene: its parameters, its choices, the
// keys that only set the start, and the bodies a pointer grabs (a force event pushes them).
#include <algorithm>

#include "study/parameters.h"
#include "study/perturb.h"
#include "systems/beanie/beanie_parts.h"
#include "systems/beanie/beanie_view.h"

namespace ambient::study {

void beanieParameters(const scene::SceneSpec& spec, std::vector<Parameter>& out) {
  const sim::PlatformParams& pl = spec.beanie().platform;
  addParameter(out, "platform", "platform.M", "M", pl.M);
  addParameter(out, "platform", "platform.amplitude", "A", pl.amplitude);
  addParameter(out, "platform", "platform.omega", "omega", pl.omega, 0.005);
  addParameter(out, "platform", "platform.K", "K", pl.K);
  addParameter(out, "platform", "platform.c", "c", pl.c);
  for (size_t i = 0; i < spec.beanie().beanies.size(); ++i) {
    const std::string g = "beanie " + std::to_string(i + 1), k = "beanie." + std::to_string(i + 1) + ".";
    const sim::BeanieParams& b = spec.beanie().beanies[i];
    const sim::BeanieStart& s = spec.beanie().starts[i];
    addParameter(out, g, k + "m", "m", b.m);
    addParameter(out, g, k + "B", "B", b.B);
    addParameter(out, g, k + "C", "C", b.C);
    addParameter(out, g, k + "a", "a", b.a);
    addParameter(out, g, k + "k", "k", b.k);
    addParameter(out, g, k + "x", "x", s.x);
    addParameter(out, g, k + "y", "y", s.y);
    addParameter(out, g, k + "theta", "theta", s.theta);
    addParameter(out, g, k + "phi", "phi", s.phi);
    addParameter(out, g, k + "thetad", "thetad", s.thetad);
    addParameter(out, g, k + "phid", "phid", s.phid);
  }
}

std::vector<std::pair<std::string, std::string>> beanieStartKeys() {
  return {{"beanie", "x"},   {"beanie", "y"},      {"beanie", "theta"}, {"beanie", "phi"},
          {"beanie", "xd"},  {"beanie", "yd"},     {"beanie", "thetad"}, {"beanie", "phid"},
          {"platform", "x"}, {"platform", "y"},    {"platform", "xd"},  {"platform", "yd"}};
}

std::vector<Choice> beanieChoices(const scene::SceneSpec& spec) {
  const std::vector<std::string> drives = {"free", "servo", "holonomic", "accel", "tethered"};
  return {{"platform", "platform.drive", "drive", drives, static_cast<int>(spec.beanie().platform.drive)}};
}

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

}  // namespace ambient::study
