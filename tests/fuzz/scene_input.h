#pragma once
// The scene fuzz target's input format, shared with the regression test that replays it:
// a TOML text whose lines starting with "#set " (TOML comments, so every seed is a valid scene)
// also give up to kMaxOverrides --set options, applied in order.
#include <string>
#include <string_view>
#include <vector>

#include "scene/load_scene.h"

namespace ambient::fuzz {

constexpr size_t kMaxOverrides = 4;

struct SceneInput {
  std::string toml;
  std::vector<std::string> overrides;
};

inline SceneInput splitSceneInput(std::string_view bytes) {
  SceneInput in{std::string(bytes), {}};
  constexpr std::string_view marker = "#set ";
  size_t start = 0;
  while (start < bytes.size() && in.overrides.size() < kMaxOverrides) {
    size_t end = bytes.find('\n', start);
    if (end == std::string_view::npos) end = bytes.size();
    const std::string_view line = bytes.substr(start, end - start);
    if (line.substr(0, marker.size()) == marker) in.overrides.emplace_back(line.substr(marker.size()));
    start = end + 1;
  }
  return in;
}

// Loads the input as `ambient render scene.toml --set ...` would: a valid spec or a SceneError.
// Anything else escaping (another exception, a crash, a sanitizer report) is a bug.
inline void loadSceneInput(std::string_view bytes) {
  const SceneInput in = splitSceneInput(bytes);
  try {
    (void)scene::SceneDocument::fromText("fuzz.toml", in.toml).spec(in.overrides);
  } catch (const scene::SceneError&) {
  }
}

}  // namespace ambient::fuzz
