// The registry of systems scene/ can read; the built-in beanie and vortex entries first.
#include "scene/system_sections.h"

#include <deque>
#include <mutex>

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
  beanie.event_kinds = {"force"};
  beanie.read = [](Section& top, SceneSpec& spec) {
    spec.model = sim::BeanieSystemSpec{};
    readBeanieSystem(top, spec);
  };
  SystemSections vortex;
  vortex.name = "vortex";
  vortex.layers = {"flow", "streamlines", "trails", "vortices", "body", "path", "colorbar", "overlay"};
  vortex.frames = {"world", "body"};
  vortex.default_panel = "snapshot";
  vortex.event_kinds = {"vortex", "ejection"};
  vortex.read = [](Section& top, SceneSpec& spec) {
    spec.model = sim::VortexSystemSpec{};
    readVortexSystem(top, spec);
  };
  return {beanie, vortex};
}

// the entries, guarded: sweeps and figures load scenes on several threads
struct Registry {
  std::mutex mutex;
  std::deque<SystemSections> entries = builtIn();  // a deque: entries never move
};
Registry& registry() {
  static Registry r;
  return r;
}

}  // namespace

void registerSystemSections(SystemSections s) {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  for (SystemSections& e : r.entries)
    if (e.name == s.name) {
      e = std::move(s);
      return;
    }
  r.entries.push_back(std::move(s));
}

const SystemSections* findSystemSections(const std::string& name) {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  for (const SystemSections& e : r.entries)
    if (e.name == name) return &e;
  return nullptr;
}

std::vector<std::string> systemNames() {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  std::vector<std::string> names;
  for (const SystemSections& e : r.entries) names.push_back(e.name);
  return names;
}

std::vector<KeyInfo> registeredSystemKeys() {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  std::vector<KeyInfo> keys;
  for (const SystemSections& e : r.entries) keys.insert(keys.end(), e.keys.begin(), e.keys.end());
  return keys;
}

const SystemSections& system(const SceneSpec& spec) {
  const SystemSections* s = findSystemSections(spec.system);
  if (!s) throw SceneError(spec.path + ": no system named '" + spec.system + "' is registered");
  return *s;
}

}  // namespace ambient::scene
