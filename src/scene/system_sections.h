#pragma once
// What scene/ needs to know of a physical system: its name in [scene] system = "...", the
// sections it reads into SceneSpec::model, the [view] layers it draws and what its [figure]
// panels and [sweep]s default to. beanie and vortex are registered here; another system adds
// its own entry (study::registerSystem does, as part of the system's one registration).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "scene/scene_keys.h"
#include "scene/scene_spec.h"

namespace ambient::scene {

class Section;

// one kind of [[event]] a system takes: its name (kind = "..."), its keys besides kind ("t" and
// the kind's own) and the reader that adds the event at time t (s) to spec.model (throws
// SceneError, e.g. through Section::fail)
struct EventKind {
  std::string name;
  std::vector<std::string> keys;
  std::function<void(Section& event, double t, SceneSpec& spec)> read;
};

struct SystemSections {
  std::string name;                       // [scene] system = name
  std::vector<std::string> layers;        // the [view] layers it draws
  std::vector<std::string> frames = {"world"};  // the [view] frames its views implement
  std::string default_panel = "timeseries";  // a [[figure.panel]]'s kind when none is given
  // [sweep]: the metrics it measures (the first is the default; none: [sweep] is refused), how
  // many agents 'beanie' may pick (none: 1), and what it adds once [sweep] is read
  std::vector<std::string> sweep_metrics;
  std::function<int(const SceneSpec& spec)> sweep_agents;
  std::function<void(SceneSpec& spec)> finish_sweep;
  // the [[event]] kinds it takes; none: [[event]] is refused. check_events (optional) sees the
  // whole list once every event is read (e.g. a cap on what they add)
  std::vector<EventKind> events;
  std::function<void(Section& top, const SceneSpec& spec)> check_events;
  // [view] follow: the subjects besides "all" the group and follow cameras keep in view, as a
  // refusal lists them ("\"all\" or \"cylinder\""), and the reader of a name (nullopt: not
  // one of them; it may refuse a name itself with Section::fail, e.g. a number out of range)
  std::string follow_hint;
  std::function<std::optional<FollowSpec>(Section& view, const std::string& name, const SceneSpec& spec)> follow;
  // reads the system's own sections from the top table into spec.model (throws SceneError)
  std::function<void(Section& top, SceneSpec& spec)> read;
  // the keys of its own sections, checked against `read` as the key table's are
  // (scene_keys.h); the built-in systems' are in the key table itself
  std::vector<KeyInfo> keys;
};

// for event readers: a number the kind requires ("a kind = \"k\" event needs 'key'"), and a
// time as refusals write it ("2.5 s")
double requiredEventNumber(Section& event, const std::string& key, Range range, const std::string& kind);
std::string eventSeconds(double t);

// Adds (or replaces) the entry of `s.name`.
void registerSystemSections(SystemSections s);
// nullptr for an unknown name
const SystemSections* findSystemSections(const std::string& name);
// every registered name, in registration order (beanie, vortex, then others)
std::vector<std::string> systemNames();
// the keys of every registered system's own sections (none for the built-in ones)
std::vector<KeyInfo> registeredSystemKeys();

}  // namespace ambient::scene
