#pragma once
// The committed inputs of a fuzz target, for the tests that replay them: its seeds
// (tests/fuzz/corpus/TARGET/) and every input that once crashed it
// (tests/fuzz/regressions/TARGET/). Needs AMBIENT_SOURCE_DIR (every test target defines it).
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace ambient::fuzz {

inline const std::filesystem::path& fuzzDir() {
  static const std::filesystem::path dir = std::filesystem::path(AMBIENT_SOURCE_DIR) / "tests" / "fuzz";
  return dir;
}

// A file's bytes ("" when it cannot be read).
inline std::string bytesOf(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The files of corpus/TARGET and regressions/TARGET.
inline std::vector<std::filesystem::path> inputsOf(const std::string& target) {
  std::vector<std::filesystem::path> files;
  for (const char* kind : {"corpus", "regressions"}) {
    const std::filesystem::path dir = fuzzDir() / kind / target;
    if (!std::filesystem::is_directory(dir)) continue;
    for (const auto& entry : std::filesystem::directory_iterator(dir))
      if (entry.is_regular_file()) files.push_back(entry.path());
  }
  return files;
}

}  // namespace ambient::fuzz
