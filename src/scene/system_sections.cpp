// The registry of systems scene/ can read; the built-in beanie and vortex entries first.
#include "scene/system_sections.h"

#include <deque>
#include <utility>

#include "scene/named_registry.h"
#include "scene/scene_error.h"
#include "scene/sections.h"

namespace ambient::scene {
namespace {

std::deque<SystemSections> builtIn() {
  SystemSections beanie;
  beanie.name = "beanie";
  beanie.layers = {"platform", "trail", "ghosts", "beanie", "overlay"};
  beanie.frames = {"world", "platform"};
  beanie.sweep_metrics = true;
  beanie.events = beanieEvents();
  beanie.follow_hint = "\"all\", \"beanies\", \"centroid\", \"platform\" or \"beanie N\"";
  beanie.follow = readBeanieFollow;
  beanie.read = [](Section& top, SceneSpec& spec) {
    spec.model = sim::BeanieSystemSpec{};
    readBeanieSystem(top, spec);
  };
  SystemSections vortex;
  vortex.name = "vortex";
  vortex.layers = {"flow", "streamlines", "trails", "vortices", "body", "path", "colorbar", "overlay"};
  vortex.frames = {"world", "body"};
  vortex.default_panel = "snapshot";
  vortex.events = vortexEvents();
  vortex.check_events = checkVortexEvents;
  vortex.follow_hint = "\"all\" or \"cylinder\"";
  vortex.follow = readVortexFollow;
  vortex.read = [](Section& top, SceneSpec& spec) {
    spec.model = sim::VortexSystemSpec{};
    readVortexSystem(top, spec);
  };
  return {beanie, vortex};
}

// the entries, guarded (sweeps and figures load scenes on several threads); an entry handed
// out is never changed, a replacement is a new one
NamedRegistry<SystemSections>& registry() {
  static NamedRegistry<SystemSections> r;
  static const bool filled = [] {
    for (SystemSections& s : builtIn()) r.add(s.name, s);
    return true;
  }();
  (void)filled;
  return r;
}

}  // namespace

void registerSystemSections(SystemSections s) {
  const std::string name = s.name;
  registry().add(name, std::move(s));
}

const SystemSections* findSystemSections(const std::string& name) { return registry().find(name); }

std::vector<std::string> systemNames() {
  std::vector<std::string> names;
  for (const auto& e : registry().all()) names.push_back(e->name);
  return names;
}

std::vector<KeyInfo> registeredSystemKeys() {
  std::vector<KeyInfo> keys;
  for (const auto& e : registry().all()) keys.insert(keys.end(), e->keys.begin(), e->keys.end());
  return keys;
}

const SystemSections& system(const SceneSpec& spec) {
  const SystemSections* s = findSystemSections(spec.system);
  if (!s) throw SceneError(spec.path + ": no system named '" + spec.system + "' is registered");
  return *s;
}

}  // namespace ambient::scene
