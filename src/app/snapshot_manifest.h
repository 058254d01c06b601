#pragma once
// The manifest of `ambient snapshot check|update`: a TOML file naming the goldens' directory,
// the default tolerances and one [[case]] per picture (scene, time, size, overrides).
#include <optional>
#include <string>
#include <vector>

#include "image/compare.h"

namespace ambient::app {

// One picture: a scene rendered as `ambient render SCENE --at T --width W --height H --set …`
// would render it (a [figure] scene without `at` as its figure).
struct SnapshotCase {
  std::string name;                 // [A-Za-z0-9_.-]+, unique; the golden is <dir>/<name>.png
  std::string scene;                // path resolved against the manifest's directory
  std::string scene_as_written;     // as the manifest spells it (reports)
  std::optional<double> at;         // s, simulated time
  std::optional<int> width, height; // px
  std::vector<std::string> sets;    // "section.key=value", in order
  image::CompareOptions tolerance;  // the manifest's defaults unless the case loosens them
  std::string reason;               // why the case's tolerance differs (required then)
  std::string where;                // manifest:line:col of the case, for messages
};

struct SnapshotManifest {
  std::string path;                 // as given
  std::string dir;                  // goldens' directory, resolved against the manifest's
  std::vector<SnapshotCase> cases;  // in file order

  std::string goldenPath(const SnapshotCase& c) const { return dir + "/" + c.name + ".png"; }
};

// Reads and validates a manifest. Throws scene::SceneError with manifest:line:col for a TOML
// error, an unknown key or section (with "did you mean"), a wrong type or range, a missing or
// duplicated name, a scene file that does not exist, or a per-case tolerance without `reason`.
SnapshotManifest loadManifest(const std::string& path);

// The cases named in `only` (all when empty), in manifest order. Throws UsageError for a name
// that is not in the manifest, with a "did you mean".
std::vector<SnapshotCase> selectCases(const SnapshotManifest& m, const std::vector<std::string>& only);

}  // namespace ambient::app
