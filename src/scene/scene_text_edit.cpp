// Overrides applied to a scene's own text (scene_text_edit.h). The text is taken as lines:
// section headers ([name], [[name]]) split it into sections; an override finds its section
// (the Nth [[name]] for name.N.key) and in it the line `key = value`, whose value it replaces.
#include "scene/scene_text_edit.h"

#include <charconv>
#include <cstdio>
#include <map>
#include <sstream>

#include <toml++/toml.h>

namespace ambient::scene {
namespace {

struct Section {
  std::string name;   // "" for the keys before the first header
  bool array = false; // [[name]]
  int index = 0;      // 1-based among the [[name]] of the same name
  size_t first = 0;   // line of the header (0 and no header for the top)
  size_t end = 0;     // one past its last line
};

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

// where a value ends: before a comment outside any string, or at the end of the line
size_t valueEnd(const std::string& line, size_t from) {
  char quote = 0;
  for (size_t i = from; i < line.size(); ++i) {
    const char c = line[i];
    if (quote) {
      if (c == '\\' && quote == '"') ++i;
      else if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#') {
      size_t e = i;
      while (e > from && (line[e - 1] == ' ' || line[e - 1] == '\t')) --e;
      return e;
    }
  }
  size_t e = line.size();
  while (e > from && (line[e - 1] == ' ' || line[e - 1] == '\t' || line[e - 1] == '\r')) --e;
  return e;
}

// the header's name of a line "[a.b]" or "[[a.b]]" (comment allowed after), if it is one
std::optional<std::pair<std::string, bool>> headerOf(const std::string& line) {
  const std::string t = trim(line.substr(0, valueEnd(line, 0)));
  if (t.size() >= 4 && t.rfind("[[", 0) == 0 && t.compare(t.size() - 2, 2, "]]") == 0)
    return std::make_pair(trim(t.substr(2, t.size() - 4)), true);
  if (t.size() >= 2 && t.front() == '[' && t.back() == ']') return std::make_pair(trim(t.substr(1, t.size() - 2)), false);
  return std::nullopt;
}

std::vector<Section> sectionsOf(const std::vector<std::string>& lines) {
  std::vector<Section> out{{"", false, 0, 0, lines.size()}};
  std::map<std::string, int> counts;
  for (size_t i = 0; i < lines.size(); ++i) {
    const auto h = headerOf(lines[i]);
    if (!h) continue;
    out.back().end = i;
    out.push_back({h->first, h->second, h->second ? ++counts[h->first] : 0, i, lines.size()});
  }
  return out;
}

// the line of `key = ...` in a section, if it has one (a dotted or quoted key is not matched)
std::optional<size_t> keyLine(const std::vector<std::string>& lines, const Section& s, const std::string& key) {
  for (size_t i = s.name.empty() ? 0 : s.first + 1; i < s.end; ++i) {
    const std::string& l = lines[i];
    const size_t eq = l.find('=');
    if (eq == std::string::npos || trim(l).rfind('#', 0) == 0) continue;
    if (trim(l.substr(0, eq)) == key) return i;
  }
  return std::nullopt;
}

// whether a value on one line is complete (no array or inline table open past the line end)
bool oneLine(const std::string& value) {
  int depth = 0;
  char quote = 0;
  for (char c : value) {
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return depth == 0 && value.find("\"\"\"") == std::string::npos && value.find("'''") == std::string::npos;
}

// a double in the shortest form that reads back to it, always with a point or exponent (so it
// stays a TOML float)
std::string shortest(double d) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, d);
  std::string s(buf, r.ptr);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

// a TOML basic string, "double-quoted" as the scene guide writes them
std::string basicString(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\', out += c;
    else if (c == '\n') out += "\\n";
    else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else out += c;
  }
  return out + "\"";
}

// a TOML value as one line of a [[name]] table: key = value, numbers tidied
std::string tableLines(const toml::table& t) {
  std::ostringstream out;
  // kind and t first, as the scene guide writes events; then the rest in key order
  std::vector<std::string> keys;
  for (const char* k : {"kind", "t"})
    if (t.contains(k)) keys.push_back(k);
  for (const auto& [k, v] : t)
    if (k.str() != "kind" && k.str() != "t") keys.emplace_back(k.str());
  for (const std::string& k : keys) {
    const toml::node& v = *t.get(k);
    std::ostringstream value;
    if (const auto* d = v.as_floating_point()) value << shortest(d->get());
    else if (const auto* str = v.as_string()) value << basicString(str->get());
    else v.visit([&](auto&& x) { value << x; });
    out << k << " = " << value.str() << "\n";
  }
  return out.str();
}

}  // namespace

std::string tidyValue(const std::string& value) {
  const std::string v = trim(value);
  // only plain decimal floats: an integer, string, array or bool is kept as written
  if (v.find_first_of(".eE") == std::string::npos || v.find_first_not_of("0123456789+-.eE") != std::string::npos)
    return v;
  double d = 0;
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), d);
  if (ec != std::errc() || end != v.data() + v.size()) return v;
  return shortest(d);
}

std::optional<std::string> editSceneText(const std::string& text, const std::vector<std::string>& overrides) {
  std::vector<std::string> lines;
  {
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
  }
  std::string appended;  // [[name]] tables from name+={...}, at the end
  for (const std::string& o : overrides) {
    const size_t eq = o.find('=');
    if (eq == std::string::npos || eq == 0) return std::nullopt;
    // name+={...}: a new [[name]] table at the end
    if (o[eq - 1] == '+') {
      try {
        toml::table parsed = toml::parse("v = " + o.substr(eq + 1));
        const toml::table* t = parsed.get("v") ? parsed.get("v")->as_table() : nullptr;
        if (!t) return std::nullopt;
        appended += "\n[[" + o.substr(0, eq - 1) + "]]\n" + tableLines(*t);
      } catch (const toml::parse_error&) {
        return std::nullopt;
      }
      continue;
    }
    // section path and key: a.b.key, or arr.N.key for the Nth [[arr]]
    std::vector<std::string> parts;
    std::stringstream s(o.substr(0, eq));
    for (std::string p; std::getline(s, p, '.');) parts.push_back(p);
    if (parts.size() < 2) return std::nullopt;
    std::string name;
    int index = 0;
    for (size_t i = 0; i + 1 < parts.size(); ++i) {
      if (!parts[i].empty() && parts[i].find_first_not_of("0123456789") == std::string::npos) {
        if (index != 0 || i + 2 != parts.size()) return std::nullopt;  // only name.N.key
        index = std::stoi(parts[i]);
        continue;
      }
      name += (name.empty() ? "" : ".") + parts[i];
    }
    const std::string& key = parts.back();
    const std::string value = tidyValue(o.substr(eq + 1));
    if (!oneLine(value)) return std::nullopt;
    const std::vector<Section> sections = sectionsOf(lines);
    const Section* target = nullptr;
    for (const Section& sec : sections)
      if (sec.name == name && (index == 0 ? !sec.array : sec.array && sec.index == index)) target = &sec;
    if (target == nullptr) {
      if (index != 0) return std::nullopt;  // the loader refuses a missing [[name]] N anyway
      lines.push_back("");
      lines.push_back("[" + name + "]");
      lines.push_back(key + " = " + value);
      continue;
    }
    if (const auto at = keyLine(lines, *target, key)) {
      std::string& l = lines[*at];
      const size_t from = l.find('=') + 1;
      const size_t v0 = l.find_first_not_of(" \t", from);
      if (v0 == std::string::npos || !oneLine(l.substr(v0, valueEnd(l, v0) - v0))) return std::nullopt;
      l = l.substr(0, v0) + value + l.substr(valueEnd(l, v0));
      continue;
    }
    // a new key: after the section's last key line (trailing blank lines and comments belong
    // to what follows)
    size_t after = target->name.empty() ? 0 : target->first + 1;
    for (size_t i = after; i < target->end; ++i)
      if (!trim(lines[i]).empty() && trim(lines[i])[0] != '#') after = i + 1;
    lines.insert(lines.begin() + static_cast<long>(after), key + " = " + value);
  }
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out + appended;
}

}  // namespace ambient::scene
