// The embedded page's files with their content types.
#include "web/page_assets.h"

namespace ambient::web {

std::optional<PageAsset> pageAsset(std::string_view name) {
  const auto& files = pageFiles();
  const auto it = files.find(std::string(name));
  if (it == files.end()) return std::nullopt;
  // the three kinds of file the page is made of (cmake embeds no others)
  const std::string_view type = name.ends_with(".html") ? "text/html; charset=utf-8"
                                : name.ends_with(".js") ? "text/javascript; charset=utf-8"
                                                        : "text/css; charset=utf-8";
  return PageAsset{type, it->second};
}

}  // namespace ambient::web
