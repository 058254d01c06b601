// The beanie system's one registration: beanies on a platform (thesis Ch. 3, 4).
#include "study/system_traits.h"
#include "systems/beanie/beanie_parts.h"
#include "systems/beanie/beanie_traits.h"
#include "systems/systems.h"

namespace ambient::systems {

void registerBeanie() {
  study::SystemEntry e;
  scene::SystemSections& s = e.sections;
  s.name = "beanie";
  s.layers = {"platform", "trail", "ghosts", "beanie", "overlay"};
  s.frames = {"world", "platform"};
  s.sweep_metrics = {"mean_forward_speed", "asymptotic_headings"};
  s.sweep_agents = [](const scene::SceneSpec& spec) { return static_cast<int>(spec.beanie().beanies.size()); };
  // a sweep of the platform's drive frequency marks ω_nat and ω_mod (Fig 3.5)
  s.finish_sweep = [](scene::SceneSpec& spec) { spec.sweep.drive_frequency = spec.sweep.parameter == "platform.omega"; };
  s.events = scene::beanieEvents();
  s.follow_hint = "\"all\", \"beanies\", \"centroid\", \"platform\" or \"beanie N\"";
  s.follow = scene::readBeanieFollow;
  s.read = [](scene::Section& top, scene::SceneSpec& spec) {
    spec.model = sim::BeanieSystemSpec{};
    scene::readBeanieSystem(top, spec);
  };
  e.sampler = study::makeBeanieSampler;
  e.parameters = study::beanieParameters;
  e.choices = study::beanieChoices;
  e.start_keys = study::beanieStartKeys();
  e.plot_column = "xi1";  // the first beanie's forward speed
  e.perturb = study::beaniePerturbing();
  e.paths_panel = study::beaniePathsPanel;
  e.metric_columns = study::beanieMetricColumns;
  e.metric = study::evaluateBeanieMetric;
  study::registerSystemOf<study::BeanieTraits>(std::move(e));
}

}  // namespace ambient::systems
