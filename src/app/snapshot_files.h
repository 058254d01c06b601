#pragma once
// File helpers of `ambient snapshot`: whole files as bytes, written atomically.
#include <cstdint>
#include <string>
#include <vector>

namespace ambient::app {

// The file's bytes; empty when it cannot be read.
std::vector<uint8_t> readFileBytes(const std::string& path);

// Writes `bytes` to a temporary file beside `path` and renames it into place (creating the
// parent directories). Throws OutputError naming the path.
void writeFileAtomically(const std::string& path, const std::string& bytes);
void writeFileAtomically(const std::string& path, const std::vector<uint8_t>& bytes);

// Creates `dir` and its parents. Throws OutputError naming it.
void makeDirectories(const std::string& dir);

}  // namespace ambient::app
