#pragma once
// The scene's editable parameters, per system, with units and the validator's limits: what an
// interactive front-end (the viewer's Scene panel) lists. Each system gives its own table in its
// registration (system.h); the limits only shape the widgets, the scene's validator decides.
#include <string>
#include <vector>

#include "scene/scene_spec.h"

namespace ambient::study {

struct Parameter {
  std::string group;   // "platform", "beanie 1", "simulate"
  std::string key;     // --set key, "beanie.1.m"
  std::string label;   // "m"
  std::string unit;    // "kg" ("" = none)
  std::string limit;   // the validator's rule: "> 0", ">= 0", "" (any finite number)
  double value = 0;    // in the current spec
  double min = 0, max = 0;  // widget range (min == max: unbounded)
  double speed = 0.01;      // widget drag speed per px
};

// a parameter chosen from names ("drive", "controller")
struct Choice {
  std::string group, key, label;
  std::vector<std::string> options;
  int current = 0;
};

// the system's table, then [simulate] t_end
std::vector<Parameter> sceneParameters(const scene::SceneSpec& spec);
std::vector<Choice> sceneChoices(const scene::SceneSpec& spec);
// Whether `key` only sets the state at t = 0 (a beanie's start, a free platform's start, a
// vortex's place): a run continued from a later state does not depend on it.
bool setsInitialState(const scene::SceneSpec& spec, const std::string& key);
// the column a live plot shows first (a name of sampleColumns; "" = the first after t)
std::string defaultPlotColumn(const scene::SceneSpec& spec);

// appends one number with its unit and limits from the validator's key table (scene_keys.h,
// the registered systems' keys included); the widget's range follows the limit
void addParameter(std::vector<Parameter>& out, const std::string& group, const std::string& key,
                  const std::string& label, double value, double speed = 0.01);

}  // namespace ambient::study
