# Runs at build time (cmake -P): every file of PAGE_DIR (.html, .js, .css) as an entry of a
# name -> (content type, text) table in OUTPUT, so the server carries its page.
file(GLOB page_files ${PAGE_DIR}/*.html ${PAGE_DIR}/*.js ${PAGE_DIR}/*.css)
list(SORT page_files)
set(body "")
foreach(path ${page_files})
  get_filename_component(name ${path} NAME)
  get_filename_component(ext ${path} LAST_EXT)
  if(ext STREQUAL ".html")
    set(type "text/html; charset=utf-8")
  elseif(ext STREQUAL ".js")
    set(type "text/javascript; charset=utf-8")
  else()
    set(type "text/css; charset=utf-8")
  endif()
  file(READ ${path} text)
  string(APPEND body "    {\"${name}\", {\"${type}\", R\"ambient_page(${text})ambient_page\"}},\n")
endforeach()
file(WRITE ${OUTPUT}.tmp
"// generated from src/web/page by cmake/embed_page.cmake; do not edit\n"
"#include \"web/page_assets.h\"\n#include <map>\n#include <string>\n"
"namespace ambient::web {\n"
"const PageAsset* pageAsset(std::string_view name) {\n"
"  static const std::map<std::string, PageAsset, std::less<>> table = {\n${body}  };\n"
"  const auto it = table.find(name);\n"
"  return it == table.end() ? nullptr : &it->second;\n}\n}  // namespace ambient::web\n")
file(COPY_FILE ${OUTPUT}.tmp ${OUTPUT} ONLY_IF_DIFFERENT)
