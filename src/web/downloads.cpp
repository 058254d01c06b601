// Listing and resolving the files of the output directory.
#include "web/downloads.h"

#include "web/url_text.h"

#include <algorithm>
#include <filesystem>

namespace ambient::web {

namespace fs = std::filesystem;

bool safeFileName(std::string_view name) {
  if (name.empty() || name.size() > 255 || name.front() == '.' || !validUtf8(name)) return false;
  for (char c : name)
    if (c == '/' || c == '\\' || c == '"' || static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return false;
  return true;
}

std::vector<ExportFile> listExports(const std::string& dir, std::vector<std::string>* skipped) {
  std::vector<ExportFile> files;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (!it->is_regular_file(ec) || it->is_symlink(ec)) continue;
    if (!safeFileName(name)) {
      if (skipped && name.front() != '.') skipped->push_back(name);  // hidden files are left out silently
      continue;
    }
    ExportFile f{name, it->file_size(ec), 0};
    f.mtime_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(it->last_write_time(ec).time_since_epoch()).count();
    files.push_back(f);
  }
  std::sort(files.begin(), files.end(), [](const ExportFile& a, const ExportFile& b) { return a.name < b.name; });
  return files;
}

std::string exportFilePath(const std::string& dir, std::string_view name) {
  if (!safeFileName(name)) return "";
  const fs::path p = fs::path(dir) / std::string(name);
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(p, ec);
  if (ec || !fs::is_regular_file(st)) return "";
  return p.string();
}

const char* contentType(std::string_view name) {
  const auto ends = [&](std::string_view ext) { return name.size() >= ext.size() && name.substr(name.size() - ext.size()) == ext; };
  if (ends(".png")) return "image/png";
  if (ends(".mp4")) return "video/mp4";
  if (ends(".toml")) return "application/toml";
  return "application/octet-stream";
}

}  // namespace ambient::web
