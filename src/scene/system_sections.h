#pragma once
// What scene/ needs to know of a physical system: its name in [scene] system = "...", the
// sections it reads into SceneSpec::model, the [view] layers it draws and what its [figure]
// panels and [sweep]s default to. beanie and vortex are registered here; another system adds
// its own entry (study::registerSystem does, as part of the system's one registration).
#include <functional>
#include <string>
#include <vector>

#include "scene/scene_keys.h"
#include "scene/scene_spec.h"

namespace ambient::scene {

class Section;

struct SystemSections {
  std::string name;                       // [scene] system = name
  std::vector<std::string> layers;        // the [view] layers it draws
  std::vector<std::string> frames = {"world"};  // the [view] frames its views implement
  std::string default_panel = "timeseries";  // a [[figure.panel]]'s kind when none is given
  bool sweep_metrics = false;             // [sweep] metrics are defined for it
  // the [[event]] kinds it takes ("force"; "vortex", "ejection"); none: [[event]] is refused
  std::vector<std::string> event_kinds;
  // reads the system's own sections from the top table into spec.model (throws SceneError)
  std::function<void(Section& top, SceneSpec& spec)> read;
  // the keys of its own sections, checked against `read` as the key table's are
  // (scene_keys.h); the built-in systems' are in the key table itself
  std::vector<KeyInfo> keys;
};

// Adds (or replaces) the entry of `s.name`.
void registerSystemSections(SystemSections s);
// nullptr for an unknown name
const SystemSections* findSystemSections(const std::string& name);
// every registered name, in registration order (beanie, vortex, then others)
std::vector<std::string> systemNames();
// the keys of every registered system's own sections (none for the built-in ones)
std::vector<KeyInfo> registeredSystemKeys();

}  // namespace ambient::scene
