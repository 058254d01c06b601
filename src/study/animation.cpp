// The animations of the built-in systems: which run, which view, and how a sample reaches the
// view; makeAnimation asks the scene's system (system.h).
#include "study/animation.h"

#include "study/builtin_systems.h"
#include "study/grid_animation.h"
#include "sim/beanie_system.h"
#include "sim/vortex_system.h"
#include "viz/beanie_view.h"
#include "viz/vortex_view.h"

namespace ambient::study {
namespace {

struct BeanieSystem {
  using Run = sim::BeanieRun;
  using View = viz::BeanieView;
  using Extents = viz::BeanieExtents;
  using Sample = viz::BeanieSample;
  static std::unique_ptr<Run> makeRun(const scene::SceneSpec& s) {
    return std::make_unique<Run>(s.beanie(), s.simulate.integrator());
  }
  static View makeView(const scene::SceneSpec& s, int w, int h) {
    return View(s.view, s.beanie(), s.title, s.render.scale, w, h);
  }
  static viz::BeanieSample sample(const Run& r) {
    return viz::sampleBeanies(r.system(), r.time(), r.state());
  }
  static void addExtent(Extents& e, const Run& r) { e.add(sample(r)); }
  static viz::Frame build(const View& v, const viz::BeanieHistory& h, double t) { return v.build(h, t); }
};

struct VortexSystem {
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
  static void addExtent(Extents& e, const Run& r) { e.add(r.time(), r.state()); }
  static Sample sample(const Run& r) { return {r.time(), r.state()}; }
  static viz::Frame build(const View& v, const viz::VortexHistory& h, double t) { return v.build(h, t); }
};

}  // namespace

std::unique_ptr<Animation> makeBeanieAnimation(const scene::SceneSpec& spec, const Timeline& tl, int w, int h) {
  return std::make_unique<GridAnimation<BeanieSystem>>(spec, tl, w, h);
}

std::unique_ptr<Animation> makeVortexAnimation(const scene::SceneSpec& spec, const Timeline& tl, int w, int h) {
  return std::make_unique<GridAnimation<VortexSystem>>(spec, tl, w, h);
}

std::unique_ptr<Animation> makeAnimation(const scene::SceneSpec& spec, const Timeline& timeline,
                                         int width, int height) {
  return systemOf(spec).animation(spec, timeline, width, height);
}

}  // namespace ambient::study
