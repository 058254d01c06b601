#pragma once
// Loading scene files: parse, apply --set overrides, validate into a SceneSpec.
#include <memory>
#include <string>
#include <vector>

#include "scene/scene_error.h"
#include "scene/scene_spec.h"

namespace ambient::scene {

// What a document's specs are for. Frames: the commands that make a frame for every 1/fps s of
// video (render, view, serve: their memory and time grow with it) also refuse a video of more
// than kMaxFrames (scene/limits.h), at the key that sets its length. Data: simulate and sweep,
// which write tables, simulate any t_end (their own limits: rows, sweep points).
enum class SpecUse { Data, Frames };

// A parsed scene file, kept so that sweeps can build one spec per point cheaply.
class SceneDocument {
 public:
  // Parses `path`. Throws SceneError ("path:line:col: ...") for unreadable or invalid TOML.
  explicit SceneDocument(const std::string& path, SpecUse use = SpecUse::Data);
  // Parses `text` as the contents of a file named `path` (errors name it): tests, fuzzing.
  static SceneDocument fromText(const std::string& path, const std::string& text,
                                SpecUse use = SpecUse::Data);
  ~SceneDocument();
  SceneDocument(SceneDocument&&) noexcept;

  // Applies `overrides` ("section.key=value", "beanie.2.phi=0.5": [[arrays]] numbered from 1;
  // "name+={k = v, ...}" appends a table to the top-level [[name]] list, e.g. an [[event]])
  // on a copy of the document and validates it. Throws SceneError naming the file position or
  // the --set option of the bad value.
  SceneSpec spec(const std::vector<std::string>& overrides = {}) const;

  // The document with `overrides` applied, as TOML text (comments are not kept). Validates
  // like spec(), so the text it returns loads. Throws SceneError.
  std::string text(const std::vector<std::string>& overrides = {}) const;

  const std::string& path() const;

 private:
  SceneDocument();
  void parse(const std::string& text);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// SceneDocument(path, use).spec(overrides)
SceneSpec loadScene(const std::string& path, const std::vector<std::string>& overrides = {},
                    SpecUse use = SpecUse::Data);

}  // namespace ambient::scene
