# the browser front-end of the session (`ambient serve`): HTTP and WebSocket on Boost.Beast,
# frames as JPEG (libturbojpeg), the page embedded in the binary; above viewer, below app
pkg_check_modules(TURBOJPEG REQUIRED IMPORTED_TARGET libturbojpeg)
find_package(Boost 1.74 REQUIRED)

file(GLOB page_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/page/*)
set(page_table ${CMAKE_CURRENT_BINARY_DIR}/page_table.cpp)
add_custom_command(
  OUTPUT ${page_table}
  COMMAND ${CMAKE_COMMAND} -DPAGE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/page -DOUTPUT=${page_table}
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_page.cmake
  DEPENDS ${page_files} ${PROJECT_SOURCE_DIR}/cmake/embed_page.cmake
  COMMENT "Embedding the serve page")

ambient_layer(ambient_web)
target_sources(ambient_web PRIVATE ${page_table})
target_link_libraries(ambient_web PUBLIC ambient_viewer Boost::headers Threads::Threads PRIVATE PkgConfig::TURBOJPEG)
