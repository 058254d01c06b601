#pragma once
// Reading one TOML table of a scene file with validation (internal to scene/).
//
// Every lookup declares the key as known; finish() then reports any key in the table that no
// lookup asked for, with a "did you mean" suggestion among the known ones (f3d-style). Every
// error names file:line:col (or the --set option that supplied the value), the key and the
// section, so a user can fix it without guessing.
#include <toml++/toml.h>

#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scene/scene_error.h"
#include "scene/scene_spec.h"

namespace ambient::scene {

// where the values came from: the file, and which dotted keys --set replaced
struct SourceInfo {
  std::string path;                               // scene file as given by the user
  std::map<std::string, std::string> overridden;  // "platform.M" -> "--set platform.M=2"
};

// the constraint a number must satisfy besides being finite
enum class Range { Any, Positive, NonNegative, Unit /* [0,1] */ };
// a number's upper bound when it has none; with one (`max`), Range::Any means -max … max
inline constexpr double kNoMax = std::numeric_limits<double>::infinity();

class Section {
 public:
  // `dotted` is the --set style path ("platform", "agent.2"), `label` how errors name it
  // ("[platform]", "[[agent]] 2").
  Section(std::shared_ptr<const SourceInfo> src, const toml::table* table, std::string dotted,
          std::string label);

  bool present() const { return table_ != nullptr; }
  bool has(const std::string& key);

  // a finite number in `range`, and at most `max` (Range::Any: within ±max)
  double number(const std::string& key, double fallback, Range range = Range::Any, double max = kNoMax);
  std::optional<double> optionalNumber(const std::string& key, Range range = Range::Any, double max = kNoMax);
  int integer(const std::string& key, int fallback, int lo, int hi);
  bool boolean(const std::string& key, bool fallback);
  std::string text(const std::string& key, const std::string& fallback);
  // one of `choices`; the error lists them
  std::string choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& choices);
  // each entry a number as number() takes it
  std::vector<double> numbers(const std::string& key, size_t min_size = 0, size_t max_size = 1 << 30,
                              Range range = Range::Any, double max = kNoMax);
  std::vector<std::string> texts(const std::string& key);
  Rgba color(const std::string& key, Rgba fallback);
  // a sub-table, or an array of tables ([[agent]]), numbered from 1 in errors
  Section table(const std::string& key);
  std::vector<Section> tables(const std::string& key);

  // Declares keys as known without reading them (read elsewhere).
  void known(std::initializer_list<const char*> keys);
  void known(const std::vector<std::string>& keys);
  // Throws for any key present in the table that no lookup asked for.
  void finish() const;

  // file:line:col of a key (or its --set origin), for messages built by callers
  std::string where(const std::string& key) const;
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  const std::string& label() const { return label_; }

 private:
  const toml::node* lookup(const std::string& key);
  double toNumber(const std::string& key, const toml::node& node, Range range, double max) const;

  std::shared_ptr<const SourceInfo> src_;
  const toml::table* table_;
  std::string dotted_, label_;
  std::vector<std::string> known_;
};

// "#rrggbb", "#rrggbbaa" or [r, g, b(, a)] in 0..1
std::optional<Rgba> parseColor(const std::string& text);

}  // namespace ambient::scene
