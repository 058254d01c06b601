// Scene files: parse with toml++, apply --set overrides, dispatch to the section readers.
#include "scene/load_scene.h"

#include <charconv>
#include <filesystem>
#include <cstdint>
#include <fstream>
#include <sstream>

#include "scene/scene_text_edit.h"
#include "scene/sections.h"
#include "scene/toml_section.h"

namespace ambient::scene {

struct SceneDocument::Impl {
  std::string path;
  std::string source;  // the file's text, for text() to edit in place
  toml::table root;
  SpecUse use = SpecUse::Data;
};

namespace {

// A --set value is TOML ("2.5", "true", "[0, 1]", "\"servo\""); a bare word is a string.
void assignValue(toml::table& t, const std::string& key, const std::string& text) {
  try {
    toml::table parsed = toml::parse("v = " + text);
    if (toml::node* n = parsed.get("v")) {
      n->visit([&](auto&& x) { t.insert_or_assign(key, x); });
      return;
    }
  } catch (const toml::parse_error&) {
  }
  t.insert_or_assign(key, text);
}

std::vector<std::string> splitDots(const std::string& key) {
  std::vector<std::string> parts;
  std::stringstream s(key);
  for (std::string p; std::getline(s, p, '.');) parts.push_back(p);
  return parts;
}

bool isIndex(const std::string& s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

// a [[array]] number; one too long for size_t counts as past the end (no std::stoul throw)
size_t parseIndex(const std::string& digits) {
  size_t idx = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), idx);
  return error == std::errc() && end == digits.data() + digits.size() ? idx : SIZE_MAX;
}

// "name+={...}": appends one table to the top-level [[name]] list (creating it); returns its
// dotted key ("event.3") for error locations
std::string appendTable(toml::table& root, const std::string& option, size_t plus) {
  const std::string where = "--set " + option;
  const std::string name = option.substr(0, plus);
  if (name.empty() || name.find('.') != std::string::npos)
    throw SceneError(where + ": '+=' appends to a top-level list of tables, e.g. event+={kind = \"vortex\", t = 1}");
  toml::table entry;
  try {
    toml::table parsed = toml::parse("v = " + option.substr(plus + 2));
    const toml::table* t = parsed.get("v") ? parsed.get("v")->as_table() : nullptr;
    if (!t) throw SceneError(where + ": the value after '+=' must be an inline table {key = value, ...}");
    entry = *t;
  } catch (const toml::parse_error& e) {
    throw SceneError(where + ": the value after '+=' is not a TOML inline table (" + std::string(e.description()) + ")");
  }
  toml::node* n = root.get(name);
  if (!n) n = root.insert_or_assign(name, toml::array{}).first->second.as_array();
  toml::array* a = n->as_array();
  if (!a || (!a->empty() && !a->is_array_of_tables()))
    throw SceneError(where + ": '" + name + "' is not a list of tables ([[" + name + "]])");
  a->push_back(std::move(entry));
  return name + "." + std::to_string(a->size());
}

// puts one override into the document; returns its dotted key for error locations
std::string applyOverride(toml::table& root, const std::string& option) {
  const std::string where = "--set " + option;
  const size_t eq = option.find('=');
  if (eq == std::string::npos || eq == 0)
    throw SceneError(where + ": expected key=value (e.g. platform.M=2.5)");
  if (option[eq - 1] == '+') return appendTable(root, option, eq - 1);
  const std::vector<std::string> parts = splitDots(option.substr(0, eq));
  if (parts.size() < 2)
    throw SceneError(where + ": the key needs a section, e.g. platform.M or beanie.1.phi");
  // walk the sections; [[array]] entries are numbered from 1
  toml::table* t = &root;
  std::string dotted;
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    const std::string& p = parts[i];
    if (p.empty()) throw SceneError(where + ": empty key component");
    toml::node* n = t->get(p);
    if (n && n->is_array_of_tables()) {
      if (i + 2 >= parts.size() || !isIndex(parts[i + 1]))
        throw SceneError(where + ": [[" + p + "]] is a list: give its number, e.g. " + p +
                         ".1." + parts.back());
      const size_t idx = parseIndex(parts[++i]);
      toml::array& a = *n->as_array();
      if (idx < 1 || idx > a.size())
        throw SceneError(where + ": there is no [[" + p + "]] " + parts[i] +
                         " (the scene has " + std::to_string(a.size()) + ")");
      t = a.get(idx - 1)->as_table();
      dotted += (dotted.empty() ? "" : ".") + p + "." + parts[i];
      continue;
    }
    if (!n && isIndex(parts[i + 1]) && i + 2 < parts.size())
      throw SceneError(where + ": there is no [[" + p + "]] " + parts[i + 1] +
                       " (the scene has none)");
    if (!n) n = t->insert_or_assign(p, toml::table{}).first->second.as_table();
    if (!n->as_table()) throw SceneError(where + ": '" + p + "' is not a section");
    t = n->as_table();
    dotted += (dotted.empty() ? "" : ".") + p;
  }
  const std::string& key = parts.back();
  assignValue(*t, key, option.substr(eq + 1));
  return dotted + "." + key;
}

// the source line `line` (from 1) of `text` with a caret under `column`, for syntax errors
std::string sourceContext(const std::string& text, int line, int column) {
  std::stringstream s(text);
  std::string row;
  for (int i = 0; i < line && std::getline(s, row); ++i) {
  }
  if (line < 1 || row.empty()) return "";
  return "\n  " + row + "\n  " + std::string(column > 1 ? column - 1 : 0, ' ') + "^";
}

}  // namespace

SceneDocument::SceneDocument() : impl_(std::make_unique<Impl>()) {}

SceneDocument::SceneDocument(const std::string& path, SpecUse use) : SceneDocument() {
  impl_->path = path;
  impl_->use = use;
  // a directory opens as an empty stream on Linux: say what it is
  if (std::filesystem::is_directory(path))
    throw SceneError(path + ": is a directory, not a scene file (give a .toml file)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path + ": cannot open scene file");
  std::stringstream text;
  text << in.rdbuf();
  parse(text.str());
}

SceneDocument SceneDocument::fromText(const std::string& path, const std::string& text, SpecUse use) {
  SceneDocument doc;
  doc.impl_->path = path;
  doc.impl_->use = use;
  doc.parse(text);
  return doc;
}

void SceneDocument::parse(const std::string& text) {
  impl_->source = text;
  try {
    impl_->root = toml::parse(text, impl_->path);
  } catch (const toml::parse_error& e) {
    std::ostringstream s;
    s << impl_->path << ":" << e.source().begin.line << ":" << e.source().begin.column << ": "
      << e.description()
      << sourceContext(text, static_cast<int>(e.source().begin.line),
                       static_cast<int>(e.source().begin.column));
    throw SceneError(s.str());
  }
}

SceneDocument::~SceneDocument() = default;
SceneDocument::SceneDocument(SceneDocument&&) noexcept = default;
const std::string& SceneDocument::path() const { return impl_->path; }

SceneSpec SceneDocument::spec(const std::vector<std::string>& overrides) const {
  // overrides go into a copy, remembering which keys they replaced
  auto src = std::make_shared<SourceInfo>();
  src->path = impl_->path;
  toml::table root = impl_->root;
  for (const std::string& o : overrides) src->overridden[applyOverride(root, o)] = "--set " + o;

  Section top(src, &root, "", "the scene file");
  SceneSpec spec;
  spec.path = impl_->path;
  spec.overrides = overrides;
  readScene(top, spec);
  // a video's length in frames matters only to what makes them
  if (impl_->use == SpecUse::Frames) checkFrameCount(top, spec);
  top.finish();
  return spec;
}

std::string SceneDocument::text(const std::vector<std::string>& overrides) const {
  spec(overrides);
  toml::table root = impl_->root;
  for (const std::string& o : overrides) applyOverride(root, o);
  // the user's own text, edited (scene_text_edit.h), when that gives the same document; else
  // the document written anew
  if (const std::optional<std::string> edited = editSceneText(impl_->source, overrides)) {
    try {
      if (toml::parse(*edited) == root) return *edited;
    } catch (const toml::parse_error&) {
    }
  }
  std::ostringstream out;
  out << root << "\n";
  return out.str();
}

SceneSpec loadScene(const std::string& path, const std::vector<std::string>& overrides, SpecUse use) {
  return SceneDocument(path, use).spec(overrides);
}

}  // namespace ambient::scene
