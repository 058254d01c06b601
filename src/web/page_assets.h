#pragma once
// The page's files (src/web/page/), embedded in the binary at build time by
// cmake/embed_files.cmake, so the server needs nothing beside it and there is no build step.
#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace ambient::web {

struct PageAsset {
  std::string_view content_type;
  std::string_view body;
};

// File name -> text, as embedded.
const std::map<std::string, std::string>& pageFiles();

// The file `name` ("index.html", "client.js") with its content type, or nothing.
std::optional<PageAsset> pageAsset(std::string_view name);

}  // namespace ambient::web
