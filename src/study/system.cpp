// The registry of systems, with the built-in beanie and vortex entries.
#include "study/system.h"

#include <deque>
#include <utility>

#include "scene/named_registry.h"
#include "study/builtin_systems.h"
#include "study/errors.h"

namespace ambient::study {
namespace {

SystemEntry entryFor(const std::string& name) {
  SystemEntry e;
  e.sections = *scene::findSystemSections(name);  // scene/ registered its reading
  return e;
}

std::deque<SystemEntry> builtIn() {
  SystemEntry beanie = entryFor("beanie");
  beanie.run = makeBeanieRun;
  beanie.sampler = makeBeanieSampler;
  beanie.animation = makeBeanieAnimation;
  beanie.stepped = makeBeanieSteppedRun;
  beanie.pictures = makeBeaniePictures;
  beanie.parameters = beanieParameters;
  beanie.choices = beanieChoices;
  beanie.start_keys = beanieStartKeys();
  beanie.plot_column = "xi1";  // the first beanie's forward speed
  beanie.perturb = beaniePerturbing();
  beanie.paths_panel = beaniePathsPanel;
  beanie.metric_columns = beanieMetricColumns;
  beanie.metric = evaluateBeanieMetric;
  SystemEntry vortex = entryFor("vortex");
  vortex.run = makeVortexRun;
  vortex.sampler = makeVortexSampler;
  vortex.animation = makeVortexAnimation;
  vortex.stepped = makeVortexSteppedRun;
  vortex.pictures = makeVortexPictures;
  vortex.parameters = vortexParameters;
  vortex.start_keys = vortexStartKeys();
  vortex.plot_column = "u";  // the body's speed
  vortex.perturb = vortexPerturbing();
  vortex.paths_panel = vortexPathsPanel;
  vortex.snapshot_panel = vortexSnapshotPanel;
  return {beanie, vortex};
}

// guarded: sweeps and figures run systems on several threads; an entry handed out is never
// changed, a replacement is a new one (scene/named_registry.h)
scene::NamedRegistry<SystemEntry>& registry() {
  static scene::NamedRegistry<SystemEntry> r;
  static const bool filled = [] {
    for (SystemEntry& e : builtIn()) r.add(e.sections.name, e);
    return true;
  }();
  (void)filled;
  return r;
}

}  // namespace

void registerSystem(SystemEntry entry) {
  scene::registerSystemSections(entry.sections);
  const std::string name = entry.sections.name;
  registry().add(name, std::move(entry));
}

const SystemEntry& systemOf(const scene::SceneSpec& spec) {
  if (const SystemEntry* e = registry().find(spec.system)) return *e;
  throw UsageError(spec.path + ": no system named '" + spec.system + "' is registered");
}

void advanceOrThrow(SystemRun& run, double t, const std::string& scene_path) {
  if (!run.advanceTo(t)) throw SimulationError("simulation of " + scene_path + " failed: " + run.failure());
}

}  // namespace ambient::study
