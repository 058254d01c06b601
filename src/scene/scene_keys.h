#pragma once
// The table of every scene key: section, type, default, unit, limits, meaning. It is the
// validator's own: each Section lookup (toml_section.cpp) checks its key, type, default and
// limits against this table, and finish() checks that a section's reader asked for exactly the
// table's keys, so a key added, dropped or changed on one side only fails every scene load
// (std::logic_error). docs/scenes.md is generated from it: `ambient scene-keys --markdown`.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scene/toml_section.h"

namespace ambient::scene {

enum class KeyType { Number, Integer, Boolean, Text, Choice, Numbers, Texts, Color, Tables };

// flags of a KeyInfo: parts that depend on other keys, shown in words and not checked
constexpr unsigned kFreeDefault = 1;  // e.g. "π R²", "= interval"
constexpr unsigned kFreeLimits = 2;   // e.g. "1 … number of beanies"

struct KeyInfo {
  std::string_view section;  // reader path without [[array]] numbers: "beanie", "panel"
  std::string_view key;
  KeyType type;
  std::string_view fallback;  // the default as the reader has it ("" = empty string)
  std::string_view unit;
  std::string_view limits;    // numbers: "> 0", "≥ 0", "0 … 1" (+ ", more"); integers "lo … hi";
                              // choices: "a, b, c"; fixed-size lists: "N numbers"
  std::string_view meaning;
  unsigned flags = 0;
};

struct SectionInfo {
  std::string_view section;   // as in KeyInfo
  std::string_view heading;   // as written in a scene file: "[[beanie]]"
  std::string_view systems;   // "all", "beanie", "vortex"
  std::string_view meaning;
};

const std::vector<KeyInfo>& sceneKeys();
const std::vector<SectionInfo>& sceneSections();

// How a reader used a key, for the check against the table.
struct KeyUse {
  KeyType type;
  std::optional<double> number = {};  // Number / Integer fallback (none: optional number)
  std::string text = {};          // Text / Choice fallback, Boolean "true" / "false"
  Range range = Range::Any;       // Number, Numbers
  double max = kNoMax;            // Number, Numbers: the upper bound (Range::Any: ±max)
  int lo = 0, hi = 0;             // Integer
  const std::vector<std::string>* choices = nullptr;  // Choice
  int count = -1;                 // Numbers of a fixed size
};

// `section` is the Section's dotted path ("beanie.2", "figure.panel.1", "" for the top level, which
// holds sections and is not checked). Throws std::logic_error when the use and the table differ.
void checkKeyUse(const std::string& section, const std::string& key, const KeyUse& use);
// Every key of the section asked for, and nothing else (called by Section::finish()).
void checkSectionKeys(const std::string& section, const std::vector<std::string>& asked);

// A number's limits as the table writes them: "> 0", "≥ 0", "0 … 1", "> 0, ≤ 20", "0 … 1e6",
// "-1e6 … 1e6" ("" for any finite number); a bound as it is written there ("20", "1e6").
std::string limitsText(Range range, double max = kNoMax);
std::string boundText(double v);

// docs/scenes.md, and a plain listing (one key a line)
std::string sceneKeysMarkdown();
std::string sceneKeysText();

}  // namespace ambient::scene
