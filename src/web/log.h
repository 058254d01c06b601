#pragma once
// The server's log lines on stderr ("ambient serve: ..."), one write per line so lines of
// several threads never interleave.
#include <cstdio>
#include <string>
#include <string_view>

namespace ambient::web {

inline void logLine(const std::string& text) {
  const std::string line = "ambient serve: " + text + "\n";
  std::fwrite(line.data(), 1, line.size(), stderr);
}

// Text from a client as a log line shows it: printable ASCII (others as '?'), at most `n`
// characters, "..." when cut.
inline std::string printable(std::string_view text, size_t n = 64) {
  std::string s(text.substr(0, n));
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
  return text.size() > n ? s + "..." : s;
}

}  // namespace ambient::web
