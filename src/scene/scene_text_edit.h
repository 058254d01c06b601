#pragma once
// A scene file with --set overrides applied to its own text, as a person would edit it: the
// user's comments, section order and layout kept; a changed value replaced in place (its
// line's comment kept); a new key added at the end of its section (a new section at the end of
// the file); `name+={...}` entries appended as [[name]] tables; numbers in the shortest form
// that reads back to the same double. This is what "save as scene" writes.
#include <optional>
#include <string>
#include <vector>

namespace ambient::scene {

// `text` with `overrides` applied, or nullopt when one of them cannot be placed in the text
// (a key inside an inline table or a multi-line array, a dotted key): the caller then writes the
// document re-serialized instead. The overrides must be valid for the text (SceneDocument::spec
// accepts them); the result parses to the same document as the overrides applied by the loader.
std::optional<std::string> editSceneText(const std::string& text, const std::vector<std::string>& overrides);

// a --set value as it should read in a file: a float in the shortest form that reads back to
// the same double ("0.1", not "0.10000000000000001"), anything else as given
std::string tidyValue(const std::string& value);

}  // namespace ambient::scene
