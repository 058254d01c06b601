#pragma once
// Output paths as a user gives them: `-o out/run.mp4` works before out/ exists.
#include <filesystem>
#include <string>
#include <system_error>

#include "study/errors.h"

namespace ambient::study {

// Creates the directories above the file `path` (nothing for a bare file name). Throws
// UsageError naming the directory when it cannot be created.
inline void makeParentDirectories(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (parent.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(parent, ec);
  if (ec) throw UsageError("cannot create the directory " + parent.string() + " for " + path + ": " + ec.message());
}

}  // namespace ambient::study
