# the browser front-end of the session (`ambient serve`): HTTP and WebSocket on Boost.Beast,
# frames as JPEG (libturbojpeg) or H.264 (output/h264_stream.h), the page embedded in the binary; above viewer, below app
pkg_check_modules(TURBOJPEG REQUIRED IMPORTED_TARGET libturbojpeg)
find_package(Boost 1.74 REQUIRED)

ambient_layer(ambient_web)
ambient_embed_files(ambient_web ${CMAKE_CURRENT_SOURCE_DIR}/page web/page_assets.h ambient::web::pageFiles
                    *.html *.js *.css)
target_link_libraries(ambient_web PUBLIC ambient_frontend ambient_viewer Boost::headers Threads::Threads PRIVATE ambient_output PkgConfig::TURBOJPEG)
