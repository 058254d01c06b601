#pragma once
// Colour names of scene files: CSS/X11 basic names ("red", "steelblue") and matplotlib's
// tab10 ("tab:blue" ... "tab:cyan"), beside "#rrggbb".
#include <optional>
#include <string>
#include <vector>

#include "scene/scene_spec.h"

namespace ambient::scene {

// the opaque colour called `name` (case-insensitive), or nullopt
std::optional<Rgba> namedColor(const std::string& name);
// every known name, for "did you mean" and the docs
std::vector<std::string> colorNames();

}  // namespace ambient::scene
