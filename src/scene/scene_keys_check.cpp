// The key table against the readers (checkKeyUse, checkSectionKeys) and as documentation.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "scene/scene_keys.h"
#include "scene/system_sections.h"

namespace ambient::scene {
namespace {

// "beanie.2" -> "beanie", "figure.panel.1" -> "panel": the table names an [[array]] by its
// last part, without numbers
std::string tablePath(const std::string& section) {
  const size_t dot = section.rfind('.');
  if (dot == std::string::npos) return section;
  const std::string tail = section.substr(dot + 1);
  if (tail.empty() || tail.find_first_not_of("0123456789") != std::string::npos) return section;
  const std::string array = section.substr(0, dot);
  return array.substr(array.rfind('.') + 1);  // npos + 1 = 0: a top-level array
}

// the table's keys, then those of systems registered besides the built-in ones
std::optional<KeyInfo> findKey(const std::string& section, const std::string& key) {
  for (const KeyInfo& k : sceneKeys())
    if (k.section == section && k.key == key) return k;
  for (const KeyInfo& k : registeredSystemKeys())
    if (k.section == section && k.key == key) return k;
  return std::nullopt;
}

bool tableHasSection(const std::string& section) {
  const auto in = [&](const std::vector<KeyInfo>& keys) {
    return std::any_of(keys.begin(), keys.end(), [&](const KeyInfo& k) { return k.section == section; });
  };
  return in(sceneKeys()) || in(registeredSystemKeys());
}

[[noreturn]] void disagree(const std::string& section, const std::string& key,
                           const std::string& what) {
  throw std::logic_error("scene key table (src/scene/scene_keys.cpp) and the reader of '" +
                         section + "." + key + "' disagree: " + what);
}

// the table's limits are `want`, or `want` followed by ", further conditions"
bool limitsStartWith(std::string_view limits, const std::string& want) {
  if (want.empty()) return limits.empty();
  return limits == want || limits.substr(0, want.size() + 2) == want + ", " ||
         limits.substr(0, want.size() + 1) == want + ":";
}

std::optional<double> parseNumber(std::string_view text) {
  const std::string s(text);
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size()) return std::nullopt;
  return v;
}

bool typeMatches(KeyType table, KeyType used) {
  // choice() reads through text(), and colour arrays through numbers()
  return table == used || (table == KeyType::Choice && used == KeyType::Text) ||
         (table == KeyType::Color && used == KeyType::Numbers);
}

void checkDefault(const KeyInfo& k, const std::string& section, const KeyUse& use) {
  if (k.flags & kFreeDefault) return;
  if (use.type == KeyType::Number || use.type == KeyType::Integer) {
    const std::optional<double> v = parseNumber(k.fallback);
    if (!v || !use.number || std::abs(*v - *use.number) > 1e-12 * std::abs(*use.number))
      disagree(section, std::string(k.key), "default '" + std::string(k.fallback) + "'");
  } else if (use.type == KeyType::Boolean || use.type == KeyType::Choice ||
             (use.type == KeyType::Text && k.type == KeyType::Text)) {
    if (k.fallback != use.text)
      disagree(section, std::string(k.key),
               "default '" + std::string(k.fallback) + "' against '" + use.text + "'");
  }
}

void checkLimits(const KeyInfo& k, const std::string& section, const KeyUse& use) {
  if (k.flags & kFreeLimits) return;
  std::string want;
  bool exact = false;
  if (use.type == KeyType::Number) {
    want = limitsText(use.range, use.max);
  } else if (use.type == KeyType::Integer) {
    want = std::to_string(use.lo) + " … " + std::to_string(use.hi);
  } else if (use.type == KeyType::Choice && use.choices) {
    for (const std::string& c : *use.choices)
      if (!c.empty()) want += (want.empty() ? "" : ", ") + c;
    exact = true;
  } else if (use.type == KeyType::Numbers && k.type == KeyType::Numbers) {
    // "2 numbers", "2 numbers, -1e6 … 1e6", or the bounds alone for a list of any length
    const std::string count = use.count > 0 ? std::to_string(use.count) + " numbers" : "";
    const std::string bounds = limitsText(use.range, use.max);
    want = count + (count.empty() || bounds.empty() ? "" : ", ") + bounds;
    if (want.empty()) return;
  } else {
    return;
  }
  if (exact ? k.limits != want : !limitsStartWith(k.limits, want))
    disagree(section, std::string(k.key),
             "limits '" + std::string(k.limits) + "' against '" + want + "'");
}

}  // namespace

std::string boundText(double v) {
  // powers of ten from 1e4 as "1e6"; anything else as printf's %g
  const double e = std::round(std::log10(v));
  if (e >= 4 && v == std::pow(10.0, e)) return "1e" + std::to_string(static_cast<int>(e));
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string limitsText(Range range, double max) {
  const bool bounded = std::isfinite(max);
  const std::string m = bounded ? boundText(max) : "";
  switch (range) {
    case Range::Positive: return bounded ? "> 0, ≤ " + m : "> 0";
    case Range::NonNegative: return bounded ? "0 … " + m : "≥ 0";
    case Range::Unit: return "0 … 1";
    case Range::Any: break;
  }
  return bounded ? "-" + m + " … " + m : "";
}

void checkKeyUse(const std::string& section, const std::string& key, const KeyUse& use) {
  if (section.empty()) return;  // the top level holds sections
  const std::string path = tablePath(section);
  const std::optional<KeyInfo> k = findKey(path, key);
  if (!k) disagree(path, key, "the key is not in the table");
  if (!typeMatches(k->type, use.type)) disagree(path, key, "type");
  checkDefault(*k, path, use);
  checkLimits(*k, path, use);
}

void checkSectionKeys(const std::string& section, const std::vector<std::string>& asked) {
  if (section.empty()) return;
  const std::string path = tablePath(section);
  if (!tableHasSection(path)) disagree(path, "*", "the section is not in the table");
  for (const std::string& key : asked)
    if (!findKey(path, key)) disagree(path, key, "the key is not in the table");
  for (const std::vector<KeyInfo>& keys : {sceneKeys(), registeredSystemKeys()})
    for (const KeyInfo& k : keys)
      if (k.section == path && std::find(asked.begin(), asked.end(), k.key) == asked.end())
        disagree(path, std::string(k.key), "the reader never asks for it");
}

namespace {

const char* typeText(KeyType t) {
  switch (t) {
    case KeyType::Number: return "number";
    case KeyType::Integer: return "integer";
    case KeyType::Boolean: return "boolean";
    case KeyType::Text: return "string";
    case KeyType::Choice: return "string (one of)";
    case KeyType::Numbers: return "array of numbers";
    case KeyType::Texts: return "array of strings";
    case KeyType::Color: return "colour";
    case KeyType::Tables: return "array of tables";
  }
  return "";
}

// a default as a scene file writes it
std::string defaultText(const KeyInfo& k) {
  const bool quoted = (k.type == KeyType::Text || k.type == KeyType::Choice ||
                       k.type == KeyType::Color) &&
                      !(k.flags & kFreeDefault) && k.fallback != "palette";
  if (quoted) return "`\"" + std::string(k.fallback) + "\"`";
  if (k.fallback.empty()) return "";
  if (k.flags & kFreeDefault || k.type == KeyType::Texts || k.fallback == "automatic" ||
      k.fallback == "palette")
    return std::string(k.fallback);
  return "`" + std::string(k.fallback) + "`";
}

std::string cell(std::string_view text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

}  // namespace

std::string sceneKeysMarkdown() {
  std::ostringstream md;
  md << "# Scene keys\n\n"
        "<!-- Generated by `build/ambient scene-keys --markdown > docs/scenes.md` from the\n"
        "     validator's table (src/scene/scene_keys.cpp); do not edit by hand. -->\n\n"
        "Every key a scene file may hold, as the validator checks it. A key not listed here\n"
        "is an error (with a suggestion for near misses); so is a value of the wrong type or\n"
        "outside its limits. Numbers must be finite. Units: kg, m, s, rad; vortex scenes use a\n"
        "fluid of density 1 in two dimensions, so masses are per metre of cylinder. Any key\n"
        "can be set from the command line with `--set section.key=value` (`[[arrays]]` are\n"
        "numbered from 1: `--set beanie.2.phi=0.5`; `--set 'event+={kind = \"vortex\", t = 1}'`\n"
        "appends an `[[event]]`). How to write a scene: "
        "[scene-guide.md](scene-guide.md).\n";
  for (const SectionInfo& s : sceneSections()) {
    md << "\n## `" << s.heading << "`\n\n" << s.meaning
       << (s.systems == "all"      ? " All scenes."
           : s.systems == "beanie" ? " Beanie scenes."
           : s.systems == "vortex" ? " Vortex scenes."
                                   : " Beanie and vortex scenes.")
       << "\n\n| key | type | default | unit | limits | meaning |\n"
          "| --- | --- | --- | --- | --- | --- |\n";
    for (const KeyInfo& k : sceneKeys()) {
      if (k.section != s.section) continue;
      md << "| `" << k.key << "` | " << typeText(k.type) << " | " << cell(defaultText(k))
         << " | " << cell(k.unit) << " | " << cell(k.limits) << " | " << cell(k.meaning)
         << " |\n";
    }
  }
  return md.str();
}

std::string sceneKeysText() {
  std::ostringstream out;
  for (const SectionInfo& s : sceneSections())
    for (const KeyInfo& k : sceneKeys()) {
      if (k.section != s.section) continue;
      out << s.heading << " " << k.key << "  " << typeText(k.type);
      if (!k.fallback.empty()) out << "  default " << k.fallback;
      if (!k.unit.empty()) out << "  " << k.unit;
      if (!k.limits.empty()) out << "  " << k.limits;
      out << "\n";
    }
  return out.str();
}

}  // namespace ambient::scene
