#pragma once
// `ambient scene-keys [--markdown]`: every scene key from the validator's table
// (scene/scene_keys.h); --markdown prints docs/scenes.md.
#include <CLI/CLI.hpp>

namespace ambient::app {

struct SceneKeysArgs {
  bool markdown = false;
};
CLI::App* addSceneKeys(CLI::App& app, SceneKeysArgs& args);
int runSceneKeys(const SceneKeysArgs& args);

}  // namespace ambient::app
