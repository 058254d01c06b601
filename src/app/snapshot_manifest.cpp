// Reading a snapshot manifest (snapshot_manifest.h) with toml++, every error at file:line:col.
#include "app/snapshot_manifest.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "app/errors.h"
#include "scene/scene_error.h"

namespace ambient::app {
namespace {

namespace fs = std::filesystem;
using scene::SceneError;

const std::vector<std::string> kTopKeys = {"snapshot", "case"};
const std::vector<std::string> kSnapshotKeys = {"dir", "max_abs", "max_fraction"};
const std::vector<std::string> kCaseKeys = {"name",   "scene", "at",           "width", "height",
                                            "set",    "max_abs", "max_fraction", "reason"};

// one table of the manifest, its errors located at file:line:col
class Table {
 public:
  Table(std::string path, const toml::table& t, std::string label)
      : path_(std::move(path)), t_(t), label_(std::move(label)) {}

  std::string where(const toml::source_region& r) const {
    std::ostringstream s;
    s << path_ << ":" << r.begin.line << ":" << r.begin.column;
    return s.str();
  }
  std::string where(const std::string& key) const {
    const toml::node* n = t_.get(key);
    return where(n ? n->source() : t_.source());
  }
  [[noreturn]] void fail(const std::string& key, const std::string& message) const {
    throw SceneError(where(key) + ": " + message);
  }
  [[noreturn]] void failHere(const std::string& message) const {
    throw SceneError(where(t_.source()) + ": " + message);
  }

  // every key must be one of `known`; the first stranger is named, with a "did you mean"
  void onlyKnown(const std::vector<std::string>& known) const {
    for (auto&& [k, v] : t_) {
      const std::string key(k.str());
      if (std::find(known.begin(), known.end(), key) != known.end()) continue;
      std::string msg = "unknown key '" + key + "' in " + label_;
      const std::string hint = scene::suggestKey(key, known);
      if (!hint.empty()) msg += " (did you mean '" + hint + "'?)";
      else {
        msg += "; known keys:";
        for (const std::string& s : known) msg += " " + s;
      }
      throw SceneError(where(k.source()) + ": " + msg);
    }
  }

  std::optional<std::string> text(const std::string& key) const {
    const toml::node* n = t_.get(key);
    if (!n) return std::nullopt;
    if (!n->is_string()) fail(key, "'" + key + "' in " + label_ + " must be a string");
    return n->value<std::string>();
  }

  // a finite number within [lo, hi]
  std::optional<double> number(const std::string& key, double lo, double hi) const {
    const toml::node* n = t_.get(key);
    if (!n) return std::nullopt;
    if (!n->is_number()) fail(key, "'" + key + "' in " + label_ + " must be a number");
    const double v = *n->value<double>();
    if (!std::isfinite(v) || v < lo || v > hi) {
      std::ostringstream s;
      s << "'" << key << "' in " << label_ << " is " << v << ", outside " << lo << ".." << hi;
      fail(key, s.str());
    }
    return v;
  }

  std::optional<int> integer(const std::string& key, int lo, int hi) const {
    const toml::node* n = t_.get(key);
    if (!n) return std::nullopt;
    if (!n->is_integer()) fail(key, "'" + key + "' in " + label_ + " must be a whole number");
    const int64_t v = *n->value<int64_t>();
    if (v < lo || v > hi)
      fail(key, "'" + key + "' in " + label_ + " is " + std::to_string(v) + ", outside " +
                    std::to_string(lo) + ".." + std::to_string(hi));
    return static_cast<int>(v);
  }

  std::vector<std::string> texts(const std::string& key) const {
    const toml::node* n = t_.get(key);
    std::vector<std::string> out;
    if (!n) return out;
    const toml::array* a = n->as_array();
    if (!a) fail(key, "'" + key + "' in " + label_ + " must be an array of strings, e.g. [\"platform.M=2\"]");
    for (const toml::node& e : *a) {
      if (!e.is_string()) throw SceneError(where(e.source()) + ": '" + key + "' in " + label_ + " must hold strings");
      out.push_back(*e.value<std::string>());
    }
    return out;
  }

 private:
  std::string path_;
  const toml::table& t_;
  std::string label_;
};

// the tolerances a table sets over `base`; true when it set any
bool readTolerance(const Table& t, image::CompareOptions& base) {
  const std::optional<int> abs = t.integer("max_abs", 0, 255);
  const std::optional<double> fraction = t.number("max_fraction", 0, 1);
  if (abs) base.max_abs = *abs;
  if (fraction) base.max_fraction = *fraction;
  return abs || fraction;
}

bool validName(const std::string& s) {
  return !s.empty() && s.size() <= 120 && s[0] != '.' &&
         std::all_of(s.begin(), s.end(), [](unsigned char c) {
           return std::isalnum(c) || c == '_' || c == '-' || c == '.';
         });
}

// "section.key=value" with a non-empty key, as `--set` takes it
void checkSet(const Table& t, const std::string& s) {
  const size_t eq = s.find('=');
  if (eq == std::string::npos || eq == 0)
    t.fail("set", "'set' entry '" + s + "' is not key=value (e.g. \"platform.M=2\")");
}

SnapshotCase readCase(const Table& t, const fs::path& base, const image::CompareOptions& defaults, int index) {
  t.onlyKnown(kCaseKeys);
  SnapshotCase c;
  c.where = t.where(std::string());
  const std::optional<std::string> name = t.text("name");
  if (!name) t.failHere("[[case]] " + std::to_string(index) + " has no 'name'");
  if (!validName(*name))
    t.fail("name", "case name '" + *name + "' must be letters, digits, '_', '-' or '.' (it names the golden file)");
  c.name = *name;
  const std::optional<std::string> scene = t.text("scene");
  if (!scene) t.failHere("case '" + c.name + "' has no 'scene'");
  c.scene_as_written = *scene;
  c.scene = (base / *scene).lexically_normal().string();
  if (!fs::is_regular_file(c.scene))
    t.fail("scene", "case '" + c.name + "': scene file '" + *scene + "' not found (looked for " + c.scene + ")");
  c.at = t.number("at", 0, 1e9);
  c.width = t.integer("width", 16, 8192);
  c.height = t.integer("height", 16, 8192);
  c.sets = t.texts("set");
  for (const std::string& s : c.sets) checkSet(t, s);
  c.tolerance = defaults;
  const bool loosened = readTolerance(t, c.tolerance);
  c.reason = t.text("reason").value_or("");
  if (loosened && c.reason.empty())
    t.failHere("case '" + c.name + "' sets its own max_abs/max_fraction: say why with reason = \"...\"");
  return c;
}

toml::table parseFile(const std::string& path) {
  if (!fs::is_regular_file(path)) throw SceneError(path + ": manifest not found");
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    std::ostringstream s;
    s << path << ":" << e.source().begin.line << ":" << e.source().begin.column << ": " << e.description();
    throw SceneError(s.str());
  }
}

}  // namespace

SnapshotManifest loadManifest(const std::string& path) {
  const toml::table root = parseFile(path);
  const Table top(path, root, "the manifest");
  // the top level holds [snapshot] and [[case]] only
  for (auto&& [k, v] : root) {
    const std::string key(k.str());
    if (std::find(kTopKeys.begin(), kTopKeys.end(), key) != kTopKeys.end()) continue;
    const std::string hint = scene::suggestKey(key, kTopKeys);
    throw SceneError(top.where(k.source()) + ": unknown section or key '" + key + "'" +
                     (hint.empty() ? "; a manifest has [snapshot] and [[case]]" : " (did you mean '" + hint + "'?)"));
  }
  SnapshotManifest m;
  m.path = path;
  const fs::path base = fs::path(path).parent_path();
  image::CompareOptions defaults;
  std::string dir = "snapshots";
  if (const toml::node* s = root.get("snapshot")) {
    if (!s->is_table()) top.fail("snapshot", "'snapshot' must be a table ([snapshot])");
    const Table t(path, *s->as_table(), "[snapshot]");
    t.onlyKnown(kSnapshotKeys);
    dir = t.text("dir").value_or(dir);
    if (dir.empty()) t.fail("dir", "'dir' in [snapshot] is empty");
    readTolerance(t, defaults);
  }
  m.dir = (base / dir).lexically_normal().string();
  // the cases, each name once
  const toml::node* cases = root.get("case");
  if (!cases) throw SceneError(path + ":1:1: the manifest has no [[case]]");
  const toml::array* a = cases->as_array();
  if (!a || !a->is_array_of_tables()) top.fail("case", "'case' must be an array of tables ([[case]])");
  int index = 1;
  for (const toml::node& n : *a) {
    const Table t(path, *n.as_table(), "[[case]] " + std::to_string(index));
    SnapshotCase c = readCase(t, base, defaults, index++);
    for (const SnapshotCase& o : m.cases)
      if (o.name == c.name) t.fail("name", "case name '" + c.name + "' is used twice (first at " + o.where + ")");
    m.cases.push_back(std::move(c));
  }
  return m;
}

std::vector<SnapshotCase> selectCases(const SnapshotManifest& m, const std::vector<std::string>& only) {
  if (only.empty()) return m.cases;
  std::vector<std::string> names;
  for (const SnapshotCase& c : m.cases) names.push_back(c.name);
  for (const std::string& o : only) {
    if (std::find(names.begin(), names.end(), o) != names.end()) continue;
    const std::string hint = scene::suggestKey(o, names);
    throw UsageError("--only " + o + ": no such case in " + m.path +
                     (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
  }
  std::vector<SnapshotCase> out;
  for (const SnapshotCase& c : m.cases)
    if (std::find(only.begin(), only.end(), c.name) != only.end()) out.push_back(c);
  return out;
}

}  // namespace ambient::app
