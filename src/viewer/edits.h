#pragma once
// Edits: what the session changed in the scene, as `--set` overrides (one per key, in the
// order keys were first edited). The scene's own validator checks every edit, and "save as
// scene" writes them into the file, so an edit is never viewer-only state.
#include <string>
#include <utility>
#include <vector>

namespace ambient::viewer {

class Edits {
 public:
  // Starts from the command line's --set options ("key=value").
  explicit Edits(const std::vector<std::string>& initial = {});

  // The overrides with `key` set to `value` (replacing an earlier edit of it).
  std::vector<std::string> with(const std::string& key, const std::string& value) const;
  std::vector<std::string> without(const std::string& key) const;
  void set(const std::string& key, const std::string& value);
  // Appends a table to the top-level list `list` ("event": `--set event+={...}`); each stays,
  // in order, after the keyed edits it follows. erase(list + "+") drops them all.
  void append(const std::string& list, const std::string& table);
  std::vector<std::string> appended(const std::string& list) const;
  void erase(const std::string& key);
  std::vector<std::string> overrides() const;
  bool has(const std::string& key) const;

  // Whether an edit of `key` changes the simulation or its sample grid (anything but [view],
  // [scene] title and [render], except [render] fps and duration).
  static bool affectsSimulation(const std::string& key);

 private:
  std::vector<std::pair<std::string, std::string>> items_;
};

// A number as the shortest text that reads back as the same double ("1.2", "0.1", "1e-09").
std::string formatNumber(double v);

}  // namespace ambient::viewer
