#pragma once
// The output directory as downloads: what the page lists and what /files/NAME may serve. Only
// plain names of regular files directly in the directory (no '/', no leading '.', so neither
// "..", nor a hidden temporary file of an export still being written, nor a symlink out),
// and only names that are UTF-8 (they go to the page in a WebSocket text frame).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace ambient::web {

struct ExportFile {
  std::string name;
  uintmax_t bytes = 0;
  long long mtime_ns = 0;  // changes when an export rewrites the file
  bool operator==(const ExportFile&) const = default;
};

// Whether `name` is a file name /files/ may serve (see above); no file system access.
bool safeFileName(std::string_view name);
// The files of `dir` a page may download, by name; the regular files left out for their name
// go to `skipped` when given.
std::vector<ExportFile> listExports(const std::string& dir, std::vector<std::string>* skipped = nullptr);
// The full path of `name` in `dir` if it is safe and a regular file (no symlink); "" if not.
std::string exportFilePath(const std::string& dir, std::string_view name);
// A MIME type by extension (.png, .mp4, .toml; anything else is application/octet-stream).
const char* contentType(std::string_view name);

}  // namespace ambient::web
