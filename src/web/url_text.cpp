// Percent-decoding and UTF-8 checks.
#include "web/url_text.h"

#include <cctype>

namespace ambient::web {
namespace {

int hexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

std::optional<std::string> percentDecode(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '\0') return std::nullopt;
    if (s[i] != '%') {
      out += s[i];
      continue;
    }
    if (i + 2 >= s.size()) return std::nullopt;  // a cut-off escape
    const int hi = hexValue(s[i + 1]), lo = hexValue(s[i + 2]);
    if (hi < 0 || lo < 0 || (hi == 0 && lo == 0)) return std::nullopt;
    out += static_cast<char>(hi * 16 + lo);
    i += 2;
  }
  return out;
}

std::string percentEncode(std::string_view s) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || c == '-' || c == '.' || c == '_' || c == '~') out += c;
    else out += {'%', hex[u >> 4], hex[u & 15]};
  }
  return out;
}

std::string contentDisposition(std::string_view name) {
  std::string ascii(name);
  for (char& c : ascii)
    if (static_cast<unsigned char>(c) >= 0x7f || c == '"' || c == '\\' || static_cast<unsigned char>(c) < 0x20) c = '_';
  return "attachment; filename=\"" + ascii + "\"; filename*=UTF-8''" + percentEncode(name);
}

bool validUtf8(std::string_view s) {
  for (size_t i = 0; i < s.size();) {
    const auto b = static_cast<unsigned char>(s[i]);
    // the sequence's length and the range of its code point
    size_t n;
    unsigned long cp, min;
    if (b < 0x80) n = 1, cp = b, min = 0;
    else if ((b & 0xe0) == 0xc0) n = 2, cp = b & 0x1f, min = 0x80;
    else if ((b & 0xf0) == 0xe0) n = 3, cp = b & 0x0f, min = 0x800;
    else if ((b & 0xf8) == 0xf0) n = 4, cp = b & 0x07, min = 0x10000;
    else return false;
    if (i + n > s.size()) return false;
    for (size_t k = 1; k < n; ++k) {
      const auto c = static_cast<unsigned char>(s[i + k]);
      if ((c & 0xc0) != 0x80) return false;
      cp = (cp << 6) | (c & 0x3f);
    }
    if (cp < min || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff)) return false;
    i += n;
  }
  return true;
}

}  // namespace ambient::web
