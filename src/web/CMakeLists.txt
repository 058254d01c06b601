# the browser front-end of the session (`ambient serve`): HTTP and WebSocket on Boost.Beast,
# frames as JPEG (libturbojpeg) or H.264 (output/h264_stream.h), the page embedded in the binary; above frontend, below app
pkg_check_modules(TURBOJPEG REQUIRED IMPORTED_TARGET libturbojpeg)
find_package(Boost 1.74 REQUIRED)

# the page's key map (keys.js), generated from the C++ key table (viewer/keys.h) at build time
add_executable(ambient_page_keys gen/page_keys.cpp)
target_include_directories(ambient_page_keys PRIVATE ${PROJECT_SOURCE_DIR}/src)
ambient_warnings(ambient_page_keys)
set(page_keys_js ${CMAKE_CURRENT_BINARY_DIR}/page/keys.js)
add_custom_command(
  OUTPUT ${page_keys_js}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/page
  COMMAND ambient_page_keys ${page_keys_js}
  DEPENDS ambient_page_keys
  COMMENT "Writing the page's key map from viewer/keys.h"
  VERBATIM)

ambient_layer(ambient_web)
ambient_embed_files(ambient_web ${CMAKE_CURRENT_SOURCE_DIR}/page web/page_assets.h ambient::web::pageFiles
                    *.html *.js *.css FILES ${page_keys_js})
target_link_libraries(ambient_web PUBLIC ambient_frontend ambient_viewer Boost::headers Threads::Threads PRIVATE ambient_output PkgConfig::TURBOJPEG)
