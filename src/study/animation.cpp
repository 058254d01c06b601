// The animations of the two systems: which run, which view, and how a sample reaches the view.
#include "study/animation.h"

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
  static std::unique_ptr<Run> makeRun(const scene::SceneSpec& s) {
    return std::make_unique<Run>(s.beanie, s.simulate.integrator());
  }
  static viz::BeanieSample sample(const Run& r) {
    return viz::sampleBeanies(r.system(), r.time(), r.state());
  }
  static void addExtent(Extents& e, const Run& r) { e.add(sample(r)); }
  static void record(View& v, const Run& r) { v.record(sample(r)); }
  static viz::Frame build(const View& v, const Run& r) { return v.build(sample(r)); }
};

struct VortexSystem {
  using Run = sim::VortexRun;
  using View = viz::VortexView;
  using Extents = viz::VortexExtents;
  static std::unique_ptr<Run> makeRun(const scene::SceneSpec& s) {
    return std::make_unique<Run>(s.vortex, s.simulate.integrator());
  }
  static void addExtent(Extents& e, const Run& r) { e.add(r.state()); }
  static void record(View& v, const Run& r) { v.record(r.time(), r.state()); }
  static viz::Frame build(const View& v, const Run& r) { return v.build(r.time(), r.state()); }
};

}  // namespace

std::unique_ptr<Animation> makeAnimation(const scene::SceneSpec& spec, const Timeline& timeline,
                                         int width, int height) {
  if (spec.system == scene::SystemKind::Vortex)
    return std::make_unique<GridAnimation<VortexSystem>>(spec, timeline, width, height);
  return std::make_unique<GridAnimation<BeanieSystem>>(spec, timeline, width, height);
}

}  // namespace ambient::study
