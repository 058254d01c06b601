// The page's input messages -> session events, every field checked.
#include "web/messages.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <vector>

namespace ambient::web {
namespace {

using viewer::Key;

// the fields of a message split at single spaces; the last field of an edit keeps its spaces
std::vector<std::string_view> fields(std::string_view text, size_t at_most) {
  std::vector<std::string_view> out;
  while (!text.empty() && out.size() + 1 < at_most) {
    const size_t sp = text.find(' ');
    out.push_back(text.substr(0, sp));
    if (sp == std::string_view::npos) return out;
    text.remove_prefix(sp + 1);
  }
  out.push_back(text);
  return out;
}

bool number(std::string_view s, double& v, double limit) {
  if (s.empty() || s.size() > 32) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(v) && std::fabs(v) <= limit;
}

bool integer(std::string_view s, long& v, long lo, long hi) {
  if (s.empty() || s.size() > 12) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size() && v >= lo && v <= hi;
}

bool flag(std::string_view s, bool& v) {
  if (s != "0" && s != "1") return false;
  v = s == "1";
  return true;
}

// a scene key as --set takes it: letters, digits, '_' and '.', not empty
bool sceneKey(std::string_view s) {
  if (s.empty() || s.size() > 128) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.')) return false;
  return true;
}

bool printable(std::string_view s) {
  for (char c : s)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return false;
  return true;
}

Message refuse(std::string reason) { return Refused{std::move(reason)}; }

Message pointer(char type, const std::vector<std::string_view>& f) {
  double a = 0, b = 0;
  if (type == 'm') {
    if (!number(f[1], a, 1e5) || !number(f[2], b, 1e5)) return refuse("mouse position out of range");
    return viewer::InputEvent(viewer::MouseMove{float(a), float(b)});
  }
  if (type == 'w') {
    if (!number(f[1], a, 100) || !number(f[2], b, 100)) return refuse("wheel notches out of range");
    return viewer::InputEvent(viewer::Wheel{float(a), float(b)});
  }
  long button = 0;
  bool down = false;
  if (!integer(f[1], button, 0, 2) || !flag(f[2], down)) return refuse("bad mouse button");
  return viewer::InputEvent(viewer::MouseButton{int(button), down});
}

Message keyboard(char type, const std::vector<std::string_view>& f) {
  if (type == 'k') {
    const Key key = keyByName(f[1]);
    bool down = false;
    if (key == Key::Count) return refuse("unknown key");
    if (!flag(f[2], down)) return refuse("bad key state");
    return viewer::InputEvent(viewer::KeyEvent{key, down});
  }
  if (type == 'o') {
    viewer::Modifiers m;
    if (!flag(f[1], m.ctrl) || !flag(f[2], m.shift) || !flag(f[3], m.alt) || !flag(f[4], m.super))
      return refuse("bad modifiers");
    return viewer::InputEvent(m);
  }
  long cp = 0;
  if (!integer(f[1], cp, 0x20, 0x10FFFF) || (cp >= 0xD800 && cp <= 0xDFFF) || cp == 0x7f)
    return refuse("bad text codepoint");
  return viewer::InputEvent(viewer::TextInput{uint32_t(cp)});
}

Message resize(const std::vector<std::string_view>& f) {
  long w = 0, h = 0;
  double scale = 0;
  if (!integer(f[1], w, 16, kMaxCanvasSide) || !integer(f[2], h, 16, kMaxCanvasSide))
    return refuse("canvas size out of 16.." + std::to_string(kMaxCanvasSide) + " px");
  if (!number(f[3], scale, 8) || scale < 0.25) return refuse("pixel ratio out of 0.25..8");
  return viewer::InputEvent(viewer::Resize{int(w), int(h), float(scale)});
}

// fields each type has, the letter included
size_t fieldCount(char type) {
  switch (type) {
    case 'm': case 'w': case 'b': case 'k': return 3;
    case 'o': return 5;
    case 't': case 'p': case 'c': return 2;
    case 'r': case 'e': return type == 'r' ? 4 : 3;
    default: return 0;
  }
}

}  // namespace

const char* keyName(Key key) {
  // the names are string literals (viewer/keys.h), so their views end in a NUL
  const int i = static_cast<int>(key);
  return i >= 0 && i < static_cast<int>(Key::Count) ? viewer::kKeys[i].name.data() : "?";
}

Key keyByName(std::string_view name) {
  for (const viewer::KeySpelling& k : viewer::kKeys)
    if (name == k.name) return k.key;
  return Key::Count;
}

Message parseMessage(std::string_view text) {
  if (text.size() > kMaxMessageBytes) return refuse("over " + std::to_string(kMaxMessageBytes) + " bytes");
  if (text.size() < 2 || text[1] != ' ') return refuse("no type letter");
  const char type = text[0];
  const size_t want = fieldCount(type);
  if (want == 0) return refuse("unknown type");
  if (type != 'e' && !printable(text)) return refuse("control characters");
  const std::vector<std::string_view> f = fields(text, type == 'e' ? 3 : want + 1);
  if (f.size() != want) return refuse("expected " + std::to_string(want - 1) + " fields");
  switch (type) {
    case 'm': case 'w': case 'b': return pointer(type, f);
    case 'k': case 'o': case 't': return keyboard(type, f);
    case 'r': return resize(f);
    case 'c':
      if (f[1] == "jpeg") return CodecMessage{Codec::Jpeg};
      if (f[1] == "h264") return CodecMessage{Codec::H264};
      return refuse("unknown codec");
    case 'p': {
      long id = 0;
      if (!integer(f[1], id, 0, 0xFFFFFFFFL)) return refuse("bad ping id");
      return PingMessage{uint32_t(id)};
    }
    default: {  // 'e'
      if (!sceneKey(f[1])) return refuse("bad scene key");
      if (f[2].empty() || f[2].size() > 1024 || !printable(f[2])) return refuse("bad value");
      return EditMessage{std::string(f[1]), std::string(f[2])};
    }
  }
}

}  // namespace ambient::web
