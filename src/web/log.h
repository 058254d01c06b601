#pragma once
// The server's log lines on stderr ("ambient serve: ..."), one write per line so lines of
// several threads never interleave.
#include <cstdio>
#include <string>

namespace ambient::web {

inline void logLine(const std::string& text) {
  const std::string line = "ambient serve: " + text + "\n";
  std::fwrite(line.data(), 1, line.size(), stderr);
}

}  // namespace ambient::web
