// Validated reads from one TOML table, with positions and "did you mean" for unknown keys.
#include "scene/toml_section.h"

#include "scene/color_names.h"
#include "scene/scene_keys.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ambient::scene {
namespace {

std::string position(const std::string& path, const toml::source_region& r) {
  std::ostringstream s;
  s << path << ":" << r.begin.line << ":" << r.begin.column;
  return s.str();
}

const char* typeName(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::array: return "an array";
    case toml::node_type::table: return "a table";
    default: return "a date/time";
  }
}

int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

std::optional<Rgba> parseColor(const std::string& text) {
  // a name ("red", "tab:blue"), #rrggbb or #rrggbbaa
  if (auto named = namedColor(text)) return named;
  if (text.size() != 7 && text.size() != 9) return std::nullopt;
  if (text[0] != '#') return std::nullopt;
  float c[4] = {0, 0, 0, 1};
  for (size_t i = 0; i + 1 < text.size(); i += 2) {
    const int hi = hexDigit(text[i + 1]), lo = i + 2 < text.size() ? hexDigit(text[i + 2]) : -1;
    if (hi < 0 || lo < 0) return std::nullopt;
    c[i / 2] = static_cast<float>(hi * 16 + lo) / 255.0f;
  }
  return Rgba{c[0], c[1], c[2], c[3]};
}

Section::Section(std::shared_ptr<const SourceInfo> src, const toml::table* table,
                 std::string dotted, std::string label)
    : src_(std::move(src)), table_(table), dotted_(std::move(dotted)), label_(std::move(label)) {}

std::string Section::where(const std::string& key) const {
  // a value from --set is located at the option, anything else in the file
  const std::string dotted = dotted_.empty() ? key : dotted_ + "." + key;
  if (auto it = src_->overridden.find(dotted); it != src_->overridden.end()) return it->second;
  // a whole table from --set (name+={...}) is located at that option
  if (auto it = src_->overridden.find(dotted_); !dotted_.empty() && it != src_->overridden.end()) return it->second;
  if (table_) {
    for (auto&& [k, v] : *table_) {
      if (k.str() == key && k.source().begin.line) return position(src_->path, k.source());
    }
    // a section that only --set created ("--set platfrom.M=2") is located at that option
    if (table_->get(key)) {
      for (auto&& [k, origin] : src_->overridden)
        if (k.compare(0, dotted.size() + 1, dotted + ".") == 0) return origin;
    }
    if (table_->source().begin.line) return position(src_->path, table_->source());
    // a key missing from a section that only --set created: the option that created it
    for (auto&& [k, origin] : src_->overridden)
      if (k.compare(0, dotted_.size() + 1, dotted_ + ".") == 0) return origin;
  }
  return src_->path;
}

void Section::fail(const std::string& key, const std::string& message) const {
  throw SceneError(where(key) + ": " + message);
}

const toml::node* Section::lookup(const std::string& key) {
  if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.push_back(key);
  return table_ ? table_->get(key) : nullptr;
}

bool Section::has(const std::string& key) { return lookup(key) != nullptr; }

void Section::known(std::initializer_list<const char*> keys) {
  for (const char* k : keys) lookup(k);
}

void Section::known(const std::vector<std::string>& keys) {
  for (const std::string& k : keys) lookup(k);
}

double Section::toNumber(const std::string& key, const toml::node& node, Range range, double max) const {
  // integers are numbers too; nan and inf are never valid parameters
  double x;
  if (auto f = node.as_floating_point()) x = f->get();
  else if (auto i = node.as_integer()) x = static_cast<double>(i->get());
  else fail(key, "'" + key + "' in " + label_ + " must be a number, not " + typeName(node));
  if (!std::isfinite(x)) fail(key, "'" + key + "' in " + label_ + " must be finite");
  std::ostringstream v;
  v << x;
  const std::string what = "'" + key + "' in " + label_ + " must be ";
  if (range == Range::Positive && !(x > 0)) fail(key, what + "> 0 (got " + v.str() + ")");
  if (range == Range::NonNegative && !(x >= 0)) fail(key, what + ">= 0 (got " + v.str() + ")");
  if (range == Range::Unit && !(x >= 0 && x <= 1)) fail(key, what + "in [0, 1] (got " + v.str() + ")");
  // the upper bound; without a lower one, the same bound below zero
  if (range == Range::Any && !(std::abs(x) <= max))
    fail(key, what + "between -" + boundText(max) + " and " + boundText(max) + " (got " + v.str() + ")");
  if (!(x <= max)) fail(key, what + "at most " + boundText(max) + " (got " + v.str() + ")");
  return x;
}

double Section::number(const std::string& key, double fallback, Range range, double max) {
  checkKeyUse(dotted_, key, {.type = KeyType::Number, .number = fallback, .range = range, .max = max});
  const toml::node* n = lookup(key);
  return n ? toNumber(key, *n, range, max) : fallback;
}

std::optional<double> Section::optionalNumber(const std::string& key, Range range, double max) {
  checkKeyUse(dotted_, key, {.type = KeyType::Number, .range = range, .max = max});
  const toml::node* n = lookup(key);
  if (!n) return std::nullopt;
  return toNumber(key, *n, range, max);
}

int Section::integer(const std::string& key, int fallback, int lo, int hi) {
  checkKeyUse(dotted_, key, {.type = KeyType::Integer, .number = fallback, .lo = lo, .hi = hi});
  const toml::node* n = lookup(key);
  if (!n) return fallback;
  auto i = n->as_integer();
  if (!i) fail(key, "'" + key + "' in " + label_ + " must be an integer, not " + typeName(*n));
  if (i->get() < lo || i->get() > hi)
    fail(key, "'" + key + "' in " + label_ + " must be between " + std::to_string(lo) + " and " +
                  std::to_string(hi) + " (got " + std::to_string(i->get()) + ")");
  return static_cast<int>(i->get());
}

bool Section::boolean(const std::string& key, bool fallback) {
  checkKeyUse(dotted_, key, {.type = KeyType::Boolean, .text = fallback ? "true" : "false"});
  const toml::node* n = lookup(key);
  if (!n) return fallback;
  auto b = n->as_boolean();
  if (!b) fail(key, "'" + key + "' in " + label_ + " must be true or false, not " + typeName(*n));
  return b->get();
}

std::string Section::text(const std::string& key, const std::string& fallback) {
  checkKeyUse(dotted_, key, {.type = KeyType::Text, .text = fallback});
  const toml::node* n = lookup(key);
  if (!n) return fallback;
  auto s = n->as_string();
  if (!s) fail(key, "'" + key + "' in " + label_ + " must be a string, not " + typeName(*n));
  return s->get();
}

std::string Section::choice(const std::string& key, const std::string& fallback,
                            const std::vector<std::string>& choices) {
  checkKeyUse(dotted_, key, {.type = KeyType::Choice, .text = fallback, .choices = &choices});
  const std::string v = text(key, fallback);
  if (std::find(choices.begin(), choices.end(), v) != choices.end()) return v;
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "'" : ", '") + c + "'";
  const std::string hint = suggestKey(v, choices);
  fail(key, "'" + key + "' in " + label_ + " is '" + v + "', expected one of " + list +
                (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
}

std::vector<double> Section::numbers(const std::string& key, size_t min_size, size_t max_size, Range range,
                                     double max) {
  checkKeyUse(dotted_, key,
              {.type = KeyType::Numbers, .range = range, .max = max,
               .count = min_size == max_size ? int(min_size) : -1});
  const toml::node* n = lookup(key);
  if (!n) return {};
  auto a = n->as_array();
  if (!a) fail(key, "'" + key + "' in " + label_ + " must be an array of numbers");
  std::vector<double> out;
  for (const toml::node& e : *a) out.push_back(toNumber(key, e, range, max));
  if (out.size() < min_size || out.size() > max_size) {
    const std::string want = min_size == max_size ? std::to_string(min_size)
                                                  : std::to_string(min_size) + ".." +
                                                        std::to_string(max_size);
    fail(key, "'" + key + "' in " + label_ + " must have " + want + " numbers (got " +
                  std::to_string(out.size()) + ")");
  }
  return out;
}

std::vector<std::string> Section::texts(const std::string& key) {
  checkKeyUse(dotted_, key, {.type = KeyType::Texts});
  const toml::node* n = lookup(key);
  if (!n) return {};
  auto a = n->as_array();
  if (!a) fail(key, "'" + key + "' in " + label_ + " must be an array of strings");
  std::vector<std::string> out;
  for (const toml::node& e : *a) {
    auto s = e.as_string();
    if (!s) fail(key, "'" + key + "' in " + label_ + " must be an array of strings");
    out.push_back(s->get());
  }
  return out;
}

Rgba Section::color(const std::string& key, Rgba fallback) {
  checkKeyUse(dotted_, key, {.type = KeyType::Color});
  const toml::node* n = lookup(key);
  if (!n) return fallback;
  if (auto s = n->as_string()) {
    if (auto c = parseColor(s->get())) return *c;
    // a near-miss name gets a "did you mean"
    const std::string hint = s->get().empty() || s->get()[0] == '#' ? "" : suggestKey(s->get(), colorNames());
    if (!hint.empty())
      fail(key, "'" + key + "' in " + label_ + ": unknown colour name '" + s->get() +
                    "' (did you mean '" + hint + "'?)");
  } else if (n->as_array()) {
    const std::vector<double> v = numbers(key, 3, 4);
    for (double x : v)
      if (x < 0 || x > 1) fail(key, "colour components of '" + key + "' must be in [0, 1]");
    return Rgba{float(v[0]), float(v[1]), float(v[2]), v.size() == 4 ? float(v[3]) : 1.0f};
  }
  fail(key, "'" + key + "' in " + label_ + " must be a colour: a name (\"red\", \"tab:blue\"), \"#rrggbb\", \"#rrggbbaa\" or [r, g, b]");
}

Section Section::table(const std::string& key) {
  const toml::node* n = lookup(key);
  const std::string dotted = dotted_.empty() ? key : dotted_ + "." + key;
  if (n && !n->as_table()) fail(key, "'" + key + "' must be a table ([" + dotted + "])");
  return Section(src_, n ? n->as_table() : nullptr, dotted, "[" + dotted + "]");
}

std::vector<Section> Section::tables(const std::string& key) {
  checkKeyUse(dotted_, key, {.type = KeyType::Tables});
  const toml::node* n = lookup(key);
  std::vector<Section> out;
  if (!n) return out;
  auto a = n->as_array();
  // named by its full path: a single-bracket [figure.panel] is told [[figure.panel]]
  const std::string dotted = dotted_.empty() ? key : dotted_ + "." + key;
  if (!a || !a->is_array_of_tables())
    fail(key, "'" + key + "' must be an array of tables ([[" + dotted + "]])");
  int i = 1;
  for (const toml::node& e : *a) {
    const std::string idx = std::to_string(i++);
    out.emplace_back(src_, e.as_table(), dotted + "." + idx, "[[" + dotted + "]] " + idx);
  }
  return out;
}

void Section::finish() const {
  // the reader asked for exactly the keys of the table (scene_keys.h), then: any key nobody
  // asked for is a typo or a key for another system
  checkSectionKeys(dotted_, known_);
  if (!table_) return;
  for (auto&& [k, v] : *table_) {
    const std::string key(k.str());
    if (std::find(known_.begin(), known_.end(), key) != known_.end()) continue;
    const std::string hint = suggestKey(key, known_);
    std::string msg = dotted_.empty() ? "unknown section or key '" + key + "'"
                                      : "unknown key '" + key + "' in " + label_;
    if (!hint.empty()) msg += " (did you mean '" + hint + "'?)";
    else if (!known_.empty() && known_.size() <= 24) {
      msg += "; known keys:";
      for (const auto& kn : known_) msg += " " + kn;
    }
    fail(key, msg);
  }
}

}  // namespace ambient::scene
