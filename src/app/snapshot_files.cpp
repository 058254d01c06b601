// Whole-file reads and atomic writes for `ambient snapshot` (snapshot_files.h).
#include "app/snapshot_files.h"

#include <filesystem>
#include <fstream>
#include <iterator>

#include "app/errors.h"
#include "image/atomic_file.h"

namespace ambient::app {

std::vector<uint8_t> readFileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void makeDirectories(const std::string& dir) {
  std::error_code ec;
  if (dir.empty() || std::filesystem::is_directory(dir)) return;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw OutputError("cannot create directory " + dir + ": " + ec.message());
}

void writeFileAtomically(const std::string& path, const std::vector<uint8_t>& bytes) {
  makeDirectories(std::filesystem::path(path).parent_path().string());
  // the temporary file goes away on any error or signal (atomic_file.h)
  image::TempFile tmp(path);
  {
    std::ofstream out(tmp.path(), std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) throw OutputError("cannot write " + path);
  }
  try {
    tmp.commit();
  } catch (const std::exception& e) {
    throw OutputError(e.what());
  }
}

void writeFileAtomically(const std::string& path, const std::string& bytes) {
  writeFileAtomically(path, std::vector<uint8_t>(bytes.begin(), bytes.end()));
}

}  // namespace ambient::app
