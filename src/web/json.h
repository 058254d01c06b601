#pragma once
// The little JSON the server writes (status, notices to the page): strings escaped, numbers
// finite. Nothing here parses JSON; the page's messages are text lines (messages.h).
#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>

#include "web/url_text.h"

namespace ambient::web {

// (text that is not UTF-8 keeps its ASCII, every other byte becomes '?': a WebSocket text
// frame must be UTF-8, or the page drops the connection)
inline std::string jsonString(std::string_view s) {
  std::string out = "\"";
  const bool utf8 = validUtf8(s);
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (!utf8 && u >= 0x80) out += '?';
    else if (c == '"' || c == '\\') out += std::string("\\") + c;
    else if (u < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", u);
      out += buf;
    } else out += c;
  }
  return out + "\"";
}

inline std::string jsonNumber(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

}  // namespace ambient::web
