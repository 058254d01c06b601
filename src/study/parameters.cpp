// The parameter lists of the scene's system (its registration gives them), and their rows.
#include "study/parameters.h"

#include <cmath>
#include <cstdlib>
#include <utility>

#include "scene/scene_keys.h"
#include "study/system.h"

namespace ambient::study {
namespace {

// the key's section as the validator's table names it: "beanie.2.m" -> ("beanie", "m")
std::pair<std::string, std::string> tableKey(const std::string& key) {
  const size_t first = key.find('.'), last = key.rfind('.');
  return {key.substr(0, first), key.substr(last + 1)};
}

// the widget's range from the table's limits: "lo … hi", "> 0, ≤ hi", "> 0" or "≥ 0" (up to 1e9)
void widgetRange(Parameter& p) {
  const std::string& l = p.limit;
  const std::string dots = " \u2026 ", at_most = "> 0, \u2264 ";
  if (const size_t d = l.find(dots); d != std::string::npos) {
    p.min = std::strtod(l.c_str(), nullptr);
    p.max = std::strtod(l.c_str() + d + dots.size(), nullptr);
  } else if (l.rfind(at_most, 0) == 0) {
    p.min = 1e-9, p.max = std::strtod(l.c_str() + at_most.size(), nullptr);
  } else if (l == "> 0") {
    p.min = 1e-9, p.max = 1e9;
  } else if (l.rfind("\u2265 0", 0) == 0) {
    p.min = 0, p.max = 1e9;
  }
}

// appends one number with its unit and limits from the validator's key table (scene_keys.h);
// the widget's range follows the limit
}  // namespace

void addParameter(std::vector<Parameter>& out, const std::string& group, const std::string& key,
                  const std::string& label, double value, double speed) {
  Parameter p{group, key, label, "", "", value, 0, 0, speed};
  const auto [section, name] = tableKey(key);
  for (const scene::KeyInfo& k : scene::sceneKeys())
    if (k.section == section && k.key == name) {
      p.unit = std::string(k.unit);
      p.limit = std::string(k.limits);
    }
  widgetRange(p);
  out.push_back(p);
}

std::vector<Parameter> sceneParameters(const scene::SceneSpec& spec) {
  // the table the scene's system registered (none: only the run's length)
  std::vector<Parameter> out;
  if (const SystemEntry& e = systemOf(spec); e.parameters) e.parameters(spec, out);
  addParameter(out, "simulate", "simulate.t_end", "t_end", spec.simulate.t_end, 0.1);
  return out;
}

std::vector<Choice> sceneChoices(const scene::SceneSpec& spec) {
  const SystemEntry& e = systemOf(spec);
  return e.choices ? e.choices(spec) : std::vector<Choice>{};
}

bool setsInitialState(const scene::SceneSpec& spec, const std::string& key) {
  // the (section, key) of the start keys the scene's system registered
  const auto section_key = tableKey(key);
  for (const auto& k : systemOf(spec).start_keys)
    if (k == section_key) return true;
  return false;
}

std::string defaultPlotColumn(const scene::SceneSpec& spec) { return systemOf(spec).plot_column; }

}  // namespace ambient::study
