// [[event]]: timed perturbations of a run, read once [simulate] is known so that every time can
// be checked against the run. The kinds, their keys and their readers are part of each system's
// registration (SystemSections::events); this file reads what every kind shares (kind, t).
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "scene/limits.h"
#include "scene/sections.h"
#include "scene/system_sections.h"

namespace ambient::scene {
namespace {

// every registered event kind, in registration order (the same name in two systems once)
std::vector<const EventKind*> allKinds() {
  std::vector<const EventKind*> out;
  for (const std::string& name : systemNames())
    for (const EventKind& k : findSystemSections(name)->events) {
      bool seen = false;
      for (const EventKind* o : out) seen = seen || o->name == k.name;
      if (!seen) out.push_back(&k);
    }
  return out;
}

std::string seconds(double t) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%g s", t);
  return buf;
}

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}


// refuses a key of another kind, and marks the rest known (the table's check: every key asked)
void onlyKeysOf(Section& e, const EventKind& kind, const std::vector<const EventKind*>& kinds) {
  const std::vector<std::string>& mine = kind.keys;
  for (const EventKind* other : kinds)
    for (const std::string& key : other->keys) {
      if (std::find(mine.begin(), mine.end(), key) != mine.end()) continue;
      if (e.has(key))
        e.fail(key, e.label() + ": '" + key + "' is not a key of kind = \"" + kind.name + "\" events (they take " +
                        joined(mine) + ")");
    }
}

}  // namespace

double requiredEventNumber(Section& e, const std::string& key, Range range, const std::string& kind) {
  const std::optional<double> v = e.optionalNumber(key, range);
  if (!v) e.fail(key, e.label() + ": a kind = \"" + kind + "\" event needs '" + key + "'");
  return *v;
}

std::string eventSeconds(double t) { return seconds(t); }

void readEvents(Section& top, SceneSpec& spec) {
  std::vector<Section> events = top.tables("event");
  if (events.empty()) return;
  const SystemSections& sys = system(spec);
  if (events.size() > size_t(kMaxEvents))
    throw SceneError(top.where("event") + ": " + std::to_string(events.size()) + " [[event]] entries, more than the " +
                     std::to_string(kMaxEvents) + " a scene may have");
  const std::vector<const EventKind*> kinds = allKinds();
  std::vector<std::string> names, every_key;
  for (const EventKind* k : kinds) {
    names.push_back(k->name);
    for (const std::string& key : k->keys)
      if (std::find(every_key.begin(), every_key.end(), key) == every_key.end()) every_key.push_back(key);
  }
  std::vector<std::string> fits;
  for (const EventKind& k : sys.events) fits.push_back(k.name);
  for (Section& e : events) {
    if (!e.has("kind")) e.fail("kind", e.label() + ": needs kind = " + joined(names));
    const std::string kind = e.choice("kind", names.empty() ? "" : names.front(), names);
    const auto mine = std::find_if(sys.events.begin(), sys.events.end(), [&](const EventKind& k) { return k.name == kind; });
    if (mine == sys.events.end())
      e.fail("kind", e.label() + ": kind = \"" + kind + "\" does not fit a " + spec.system + " scene" +
                         (fits.empty() ? " (it takes no events)" : " (its events: " + joined(fits) + ")"));
    onlyKeysOf(e, *mine, kinds);
    const double t = requiredEventNumber(e, "t", Range::NonNegative, kind);
    if (t > spec.simulate.t_end)
      e.fail("t", e.label() + ": t = " + seconds(t) + " is after the end of the run ([simulate] t_end = " +
                      seconds(spec.simulate.t_end) + ")");
    mine->read(e, t, spec);
    e.known(every_key);
    e.finish();
  }
  if (sys.check_events) sys.check_events(top, spec);
}

}  // namespace ambient::scene
