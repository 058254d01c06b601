# viz::Frame -> cairo (PDF, SVG, image surfaces): the vector figures; no GL
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-ft cairo-pdf cairo-svg freetype2)
ambient_layer(ambient_vector)
target_link_libraries(ambient_vector PUBLIC ambient_viz ambient_image PkgConfig::CAIRO
                      PRIVATE ambient_font)
