// `ambient scene-keys`: the validator's key table, as text or as docs/scenes.md.
#include "app/scene_keys_cmd.h"

#include <cstdio>

#include "app/errors.h"
#include "scene/scene_keys.h"

namespace ambient::app {

CLI::App* addSceneKeys(CLI::App& app, SceneKeysArgs& args) {
  auto* c = app.add_subcommand("scene-keys", "List every scene key with type, default, unit and limits");
  c->add_flag("--markdown", args.markdown, "Print docs/scenes.md (Markdown tables)");
  return c;
}

int runSceneKeys(const SceneKeysArgs& args) {
  const std::string text = args.markdown ? scene::sceneKeysMarkdown() : scene::sceneKeysText();
  std::fwrite(text.data(), 1, text.size(), stdout);
  return std::fflush(stdout) == 0 ? kOk : kOutputFailed;
}

}  // namespace ambient::app
