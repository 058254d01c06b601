#pragma once
// The beanie system's traits (study/system_traits.h): its run, its view, one instant of it
// (Sample), the region it visits (Extents), and the columns and row of its sampler.
#include <memory>
#include <string>
#include <vector>

#include "scene/scene_spec.h"
#include "sim/beanie_system.h"
#include "systems/beanie/beanie_view.h"

namespace ambient::study {

// the sampler's columns and one row of them (run_sampler.h lists them)
std::vector<std::string> beanieColumns(int beanies);
void beanieRow(const viz::BeanieSample& s, std::vector<double>& row);

struct BeanieTraits {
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
  static Sample sample(const Run& r) { return viz::sampleBeanies(r.system(), r.time(), r.state()); }
  static void addExtent(Extents& e, const Run& r) { e.add(sample(r)); }
  static void addSampleExtent(Extents& e, const Sample& s) { e.add(s); }
  static viz::Frame build(const View& v, const viz::BeanieHistory& h, double t) { return v.build(h, t); }
  static std::vector<std::string> columns(const scene::SceneSpec& s) {
    return beanieColumns(static_cast<int>(s.beanie().beanies.size()));
  }
  static void row(const Sample& s, std::vector<double>& row) { beanieRow(s, row); }
  static bool continueWith(Run& r, const scene::SceneSpec& s) { return r.continueWith(s.beanie()); }
};

}  // namespace ambient::study
