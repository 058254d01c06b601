#pragma once
// The page's files (src/web/page/), embedded in the binary at build time by
// cmake/embed_page.cmake, so the server needs nothing beside it and there is no build step.
#include <string_view>

namespace ambient::web {

struct PageAsset {
  std::string_view content_type;
  std::string_view body;
};

// The file `name` ("index.html", "client.js"), or nullptr.
const PageAsset* pageAsset(std::string_view name);

}  // namespace ambient::web
