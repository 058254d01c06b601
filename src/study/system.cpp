// The registry of systems (each registers itself, src/systems/<name>/).
#include "study/system.h"

#include <utility>

#include "scene/named_registry.h"
#include "study/errors.h"

namespace ambient::study {
namespace {

// guarded: sweeps and figures run systems on several threads; an entry handed out is never
// changed, a replacement is a new one (scene/named_registry.h)
scene::NamedRegistry<SystemEntry>& registry() {
  static scene::NamedRegistry<SystemEntry> r;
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
