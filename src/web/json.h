#pragma once
// The little JSON the server writes (status, notices to the page), all through JsonWriter:
// strings escaped, numbers finite. Nothing here parses JSON; the page's messages are text
// lines (messages.h).
#include <cmath>
#include <concepts>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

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

// JsonWriter: one JSON text, written in order, the commas and the quoting its business:
//   JsonWriter j; j.begin().field("type", "ack").field("id", 7).end(); j.str()
//   -> {"type":"ack","id":7}
// A container's values follow key() inside an object and come bare inside an array. Misuse
// (a value where a key is due, end() of nothing) is a programmer's error; nothing checks it.
class JsonWriter {
 public:
  JsonWriter& begin() { return open('{'); }
  JsonWriter& end() { return close('}'); }
  JsonWriter& beginArray() { return open('['); }
  JsonWriter& endArray() { return close(']'); }
  JsonWriter& key(std::string_view k) {
    comma();
    out_ += jsonString(k);
    out_ += ':';
    after_key_ = true;
    return *this;
  }
  JsonWriter& value(std::string_view s) { return raw(jsonString(s)); }
  JsonWriter& value(const char* s) { return value(std::string_view(s)); }
  JsonWriter& value(bool b) { return raw(b ? "true" : "false"); }
  JsonWriter& value(double v) { return raw(jsonNumber(v)); }
  template <std::integral T>
  JsonWriter& value(T v) { return raw(std::to_string(v)); }
  // key(k).value(v)
  template <class T>
  JsonWriter& field(std::string_view k, const T& v) { return key(k).value(v); }

  const std::string& str() const { return out_; }

 private:
  // a value or a container starts: after a key as it is, else after a comma unless first
  void comma() {
    if (after_key_) {
      after_key_ = false;
    } else if (!first_.empty()) {
      if (!first_.back()) out_ += ',';
      first_.back() = false;
    }
  }
  JsonWriter& raw(std::string_view text) {
    comma();
    out_ += text;
    return *this;
  }
  JsonWriter& open(char c) {
    comma();
    out_ += c;
    first_.push_back(true);
    return *this;
  }
  JsonWriter& close(char c) {
    out_ += c;
    first_.pop_back();
    return *this;
  }

  std::string out_;
  std::vector<bool> first_;  // per open container: nothing in it yet
  bool after_key_ = false;
};

}  // namespace ambient::web
