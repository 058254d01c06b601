// Every key of the scene key table (scene_keys.cpp) against its reader: a representative valid
// value, set as an edit or --set sets it, loads (a table and a reader that disagree throw
// std::logic_error, which ends a session or a command); and every number key refuses values
// past its bound with a SceneError, so no accepted number can overflow downstream.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "scene/load_scene.h"
#include "scene/scene_keys.h"

using namespace ambient::scene;

namespace {

// every section a beanie scene's keys live in, each read in full: a force event, a [figure]
// with a panel ([sweep] comes from sweepSets, it needs one of three keys)
const char* kBeanie = R"(
[scene]
system = "beanie"
[simulate]
t_end = 5
[render]
[view]
[platform]
[[beanie]]
[[event]]
kind = "force"
t = 0
duration = 1
[figure]
[[figure.panel]]
kind = "timeseries"
series = ["t"]
)";

// the same for a vortex scene: a vortex and an ejection event, a schedule, a neighbour
const char* kVortex = R"(
[scene]
system = "vortex"
[simulate]
t_end = 5
[render]
[view]
[body]
[[vortex]]
x = 3
[ejection]
controller = "schedule"
schedule = [{t = 1, gamma = 0.5, alpha = 0}]
[neighbour]
[[event]]
kind = "vortex"
t = 0
x = 3
[[event]]
kind = "ejection"
t = 1
[figure]
[[figure.panel]]
kind = "snapshot"
)";

// the keys of each kind of event, in the scenes above
const std::set<std::string> kForceKeys = {"kind", "t", "duration", "target", "beanie", "fx", "fy"};
const std::set<std::string> kDropKeys = {"kind", "t", "x", "y", "gamma"};

// where a section's key is set: "beanie" -> "beanie.1.", ""  when the system has no such key
std::string prefixOf(const KeyInfo& k, const std::string& system) {
  const std::string section(k.section), key(k.key);
  if (section == "event") {
    if (system == "beanie") return kForceKeys.count(key) ? "event.1." : "";
    if (kDropKeys.count(key)) return "event.1.";
    return key == "alpha" ? "event.2." : "";
  }
  if (section == "beanie" || section == "vortex") return section + ".1.";
  if (section == "schedule") return "ejection.schedule.1.";
  if (section == "panel") return "figure.panel.1.";
  return section + ".";
}

// a [sweep] that reads all its keys, unless the key is one of its three lists itself
std::vector<std::string> sweepSets(const KeyInfo& k) {
  const std::string key(k.key);
  std::vector<std::string> sets = {"sweep.parameter=\"platform.omega\""};
  if (key != "linspace" && key != "logspace" && key != "values") sets.push_back("sweep.values=[1.0]");
  return sets;
}

// valid values the generic rule below would not give
const std::map<std::string, std::string> kValues = {
    {"scene.system", ""},  // the scene's own, below
    {"simulate.t_end", "4"},
    {"render.preset", "\"medium\""},
    {"view.layers", "[\"overlay\"]"},
    {"vortex.x", "3"},
    {"event.x", "3"},
    {"event.kind", ""},  // the event's own, below
    {"neighbour.x", "-6"},
    {"ejection.schedule", "[{t = 1, gamma = 0.5, alpha = 0}]"},
    {"sweep.parameter", "\"platform.omega\""},
    {"sweep.linspace", "[0.5, 1, 3]"},
    {"sweep.logspace", "[-1, 0, 3]"},
    {"sweep.values", "[0.5, 1]"},
    {"panel.series", "[\"t\"]"},
    {"panel.set", "[\"simulate.t_end=4\"]"},
    {"panel.t", "[0, 1]"},
    {"panel.xlim", "[0, 1]"},
    {"panel.ylim", "[0, 1]"},
};

std::string choices(const KeyInfo& k) { return std::string(k.limits.substr(0, k.limits.find(','))); }

// a value within the key's limits: its default, 0.5 for numbers, the first choice
std::string valueFor(const KeyInfo& k, const std::string& system) {
  const std::string name = std::string(k.section) + "." + std::string(k.key);
  if (name == "scene.system") return "\"" + system + "\"";
  if (name == "event.kind") return system == "beanie" ? "\"force\"" : "\"vortex\"";
  if (name == "panel.kind") return system == "beanie" ? "\"timeseries\"" : "\"snapshot\"";
  if (auto it = kValues.find(name); it != kValues.end()) return it->second;
  switch (k.type) {
    case KeyType::Number: return "0.5";
    case KeyType::Integer: return std::string(k.flags & kFreeLimits ? "1" : k.fallback);
    case KeyType::Boolean: return "true";
    case KeyType::Text: return "\"" + std::string(k.flags & kFreeDefault ? "" : k.fallback) + "\"";
    case KeyType::Choice: return "\"" + (k.flags & kFreeDefault ? choices(k) : std::string(k.fallback)) + "\"";
    case KeyType::Numbers: return "[1, 1]";
    case KeyType::Texts: return "[]";
    case KeyType::Color: return "\"#102030\"";
    case KeyType::Tables: return "[{kind = \"" + std::string(system == "beanie" ? "timeseries\", series = [\"t\"]" : "snapshot\"") + "}]";
  }
  return "";
}

bool belongsTo(const KeyInfo& k, const std::string& system) {
  for (const SectionInfo& s : sceneSections())
    if (s.section == k.section)
      return s.systems == "all" || s.systems.find(system) != std::string_view::npos;
  return false;
}

// the overrides that set `k` to `value` in `system`'s scene
std::vector<std::string> setsFor(const KeyInfo& k, const std::string& system, const std::string& value) {
  std::vector<std::string> sets = k.section == "sweep" ? sweepSets(k) : std::vector<std::string>{};
  // a force's beanie is read for target = "beanie" only
  if (k.section == "event" && k.key == "beanie") sets.push_back("event.1.target=\"beanie\"");
  sets.push_back(prefixOf(k, system) + std::string(k.key) + "=" + value);
  return sets;
}

SceneSpec load(const std::string& system, const std::vector<std::string>& sets) {
  return SceneDocument::fromText(system + ".toml", system == "beanie" ? kBeanie : kVortex).spec(sets);
}

}  // namespace

TEST(SceneKeyReaders, TheBaseScenesLoad) {
  EXPECT_NO_THROW(load("beanie", {}));
  EXPECT_NO_THROW(load("vortex", {}));
}

TEST(SceneKeyReaders, EveryKeyOfTheTableReadsARepresentativeValue) {
  std::set<std::string> covered;
  for (const KeyInfo& k : sceneKeys())
    for (const std::string system : {"beanie", "vortex"}) {
      if (!belongsTo(k, system) || prefixOf(k, system).empty()) continue;
      const std::vector<std::string> sets = setsFor(k, system, valueFor(k, system));
      try {
        load(system, sets);
      } catch (const std::logic_error& e) {
        ADD_FAILURE() << system << " scene, --set " << sets.back() << ": the table and the reader disagree: " << e.what();
      } catch (const SceneError& e) {
        ADD_FAILURE() << system << " scene, --set " << sets.back() << ": refused: " << e.what();
      }
      covered.insert(std::string(k.section) + "." + std::string(k.key));
    }
  // every key of the table in one scene or the other
  for (const KeyInfo& k : sceneKeys())
    EXPECT_TRUE(covered.count(std::string(k.section) + "." + std::string(k.key))) << k.section << "." << k.key;
}

// the value that found it: platform.size = [1, 1] ended sessions and `render --set` with exit 4
TEST(SceneKeyReaders, PlatformSizeIsRead) {
  const SceneSpec spec = load("beanie", {"platform.size=[2, 1.5]"});
  EXPECT_EQ(spec.view.plate_w, 2);
  EXPECT_EQ(spec.view.plate_h, 1.5);
}

TEST(SceneKeyReaders, EveryNumberRefusesHugeValuesNamingTheKey) {
  for (const KeyInfo& k : sceneKeys())
    for (const std::string system : {"beanie", "vortex"}) {
      if (!belongsTo(k, system) || prefixOf(k, system).empty()) continue;
      // numbers, and pairs of numbers (the lists are each a value of some key, checked as that)
      const bool pair = k.type == KeyType::Numbers && k.limits.rfind("2 numbers", 0) == 0;
      if (k.type != KeyType::Number && !pair) continue;
      for (const char* huge : {"1e39", "-1e39", "2e38", "1e308", "-1e308"}) {
        const std::string value = pair ? std::string("[") + huge + ", " + huge + "]" : huge;
        const std::string set = prefixOf(k, system) + std::string(k.key) + "=" + value;
        try {
          load(system, setsFor(k, system, value));
          ADD_FAILURE() << system << " scene accepts --set " << set;
        } catch (const SceneError& e) {
          EXPECT_NE(std::string(e.what()).find(std::string(k.key)), std::string::npos) << e.what();
        } catch (const std::exception& e) {
          ADD_FAILURE() << system << " scene, --set " << set << ": " << e.what();
        }
      }
    }
}

// a bound is inclusive, and the message gives it as the table does
TEST(SceneKeyReaders, ABoundIsAcceptedAndJustPastItRefused) {
  EXPECT_EQ(load("beanie", {"render.scale=20"}).render.scale, 20);
  EXPECT_EQ(load("beanie", {"simulate.t_end=1e6", "render.duration=10"}).simulate.t_end, 1e6);
  EXPECT_EQ(load("beanie", {"beanie.1.x=-1e6"}).beanie().starts[0].x, -1e6);
  const auto refusal = [](const std::vector<std::string>& sets) {
    try {
      load("beanie", sets);
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(refusal({"render.scale=20.5"}).find("'scale' in [render] must be at most 20 (got 20.5)"), std::string::npos);
  EXPECT_NE(refusal({"beanie.1.x=-1.5e6"}).find("'x' in [[beanie]] 1 must be between -1e6 and 1e6"), std::string::npos);
  EXPECT_NE(refusal({"platform.size=[1, 0]"}).find("'size' in [platform] must be > 0"), std::string::npos);
}

TEST(SceneKeyReaders, LimitsAreWrittenAsTheTableHasThem) {
  EXPECT_EQ(limitsText(Range::Positive), "> 0");
  EXPECT_EQ(limitsText(Range::Positive, 20), "> 0, \u2264 20");
  EXPECT_EQ(limitsText(Range::NonNegative, 1e6), "0 \u2026 1e6");
  EXPECT_EQ(limitsText(Range::Any, 1e6), "-1e6 \u2026 1e6");
  EXPECT_EQ(limitsText(Range::Any), "");
  EXPECT_EQ(boundText(1000), "1000");
  EXPECT_EQ(boundText(1e30), "1e30");
}
