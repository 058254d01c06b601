// The registry of systems, with the built-in beanie and vortex entries.
#include "study/system.h"

#include <deque>
#include <mutex>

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

// guarded: sweeps and figures run systems on several threads; a deque: entries never move
struct Registry {
  std::mutex mutex;
  std::deque<SystemEntry> entries = builtIn();
};
Registry& registry() {
  static Registry r;
  return r;
}

}  // namespace

void registerSystem(SystemEntry entry) {
  scene::registerSystemSections(entry.sections);
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  for (SystemEntry& e : r.entries)
    if (e.sections.name == entry.sections.name) {
      e = std::move(entry);
      return;
    }
  r.entries.push_back(std::move(entry));
}

const SystemEntry& systemOf(const scene::SceneSpec& spec) {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  for (const SystemEntry& e : r.entries)
    if (e.sections.name == spec.system) return e;
  throw UsageError(spec.path + ": no system named '" + spec.system + "' is registered");
}

void advanceOrThrow(SystemRun& run, double t, const std::string& scene_path) {
  if (!run.advanceTo(t)) throw SimulationError("simulation of " + scene_path + " failed: " + run.failure());
}

}  // namespace ambient::study
