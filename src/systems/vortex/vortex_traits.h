#pragma once
// The vortex system's traits (study/system_traits.h): the cylinder among point vortices, its
// run, its view, one instant of it, the region it visits, and its sampler's columns and row.
#include <memory>
#include <string>
#include <vector>

#include "scene/scene_spec.h"
#include "sim/vortex_system.h"
#include "systems/vortex/vortex_view.h"

namespace ambient::study {

std::vector<std::string> vortexColumns();
void vortexRow(double t, const sim::VortexState& s, std::vector<double>& row);

struct VortexTraits {
  using Run = sim::VortexRun;
  using View = viz::VortexView;
  using Extents = viz::VortexExtents;
  using Sample = viz::VortexSample;
  static std::unique_ptr<Run> makeRun(const scene::SceneSpec& s) {
    return std::make_unique<Run>(s.vortex(), s.simulate.integrator());
  }
  static View makeView(const scene::SceneSpec& s, int w, int h) {
    return View(s.view, s.vortex().ejection, s.title, s.render.scale, w, h);
  }
  static Sample sample(const Run& r) { return {r.time(), r.state()}; }
  static void addExtent(Extents& e, const Run& r) { e.add(r.time(), r.state()); }
  static void addSampleExtent(Extents& e, const Sample& s) { e.add(s.t, s.state); }
  static viz::Frame build(const View& v, const viz::VortexHistory& h, double t) { return v.build(h, t); }
  static std::vector<std::string> columns(const scene::SceneSpec&) { return vortexColumns(); }
  static void row(const Sample& s, std::vector<double>& row) { vortexRow(s.t, s.state, row); }
  static bool continueWith(Run& r, const scene::SceneSpec& s) { return r.continueWith(s.vortex()); }
};

}  // namespace ambient::study
