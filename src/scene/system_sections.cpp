// The registry of systems scene/ can read (each system registers itself, src/systems/).
#include "scene/system_sections.h"

#include <utility>

#include "scene/named_registry.h"
#include "scene/scene_error.h"
#include "scene/sections.h"

namespace ambient::scene {
namespace {

// the entries, guarded (sweeps and figures load scenes on several threads); an entry handed
// out is never changed, a replacement is a new one
NamedRegistry<SystemSections>& registry() {
  static NamedRegistry<SystemSections> r;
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
