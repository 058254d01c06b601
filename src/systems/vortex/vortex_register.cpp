// The vortex system's one registration: a cylinder among point vortices (thesis Ch. 5).
#include "study/system_traits.h"
#include "systems/systems.h"
#include "systems/vortex/vortex_parts.h"
#include "systems/vortex/vortex_traits.h"

namespace ambient::systems {

void registerVortex() {
  study::SystemEntry e;
  scene::SystemSections& s = e.sections;
  s.name = "vortex";
  s.layers = {"flow", "streamlines", "trails", "vortices", "body", "path", "colorbar", "overlay"};
  s.frames = {"world", "body"};
  s.default_panel = "snapshot";
  s.events = scene::vortexEvents();
  s.check_events = scene::checkVortexEvents;
  s.follow_hint = "\"all\" or \"cylinder\"";
  s.follow = scene::readVortexFollow;
  s.sweep_metrics = {"mean_forward_speed"};  // of the cylinder over the run (vortex_metric.cpp)
  s.read = [](scene::Section& top, scene::SceneSpec& spec) {
    spec.model = sim::VortexSystemSpec{};
    scene::readVortexSystem(top, spec);
  };
  e.sampler = study::makeVortexSampler;
  e.parameters = study::vortexParameters;
  e.start_keys = study::vortexStartKeys();
  e.plot_column = "u";  // the body's speed
  e.perturb = study::vortexPerturbing();
  e.paths_panel = study::vortexPathsPanel;
  e.snapshot_panel = study::vortexSnapshotPanel;
  e.metric_columns = [](const scene::SceneSpec&) { return study::vortexMetricColumns(); };
  e.metric = study::evaluateVortexMetric;
  study::registerSystemOf<study::VortexTraits>(std::move(e));
}

}  // namespace ambient::systems
