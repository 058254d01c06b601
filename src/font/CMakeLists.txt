# the text font, embedded at build time as a byte array (no GL, no FreeType here)
set(font_file ${PROJECT_SOURCE_DIR}/assets/fonts/DejaVuSans.ttf)
set(font_table ${CMAKE_CURRENT_BINARY_DIR}/embedded_font.cpp)
add_custom_command(
  OUTPUT ${font_table}
  COMMAND ${CMAKE_COMMAND} -DFONT=${font_file} -DOUTPUT=${font_table}
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_font.cmake
  DEPENDS ${font_file} ${PROJECT_SOURCE_DIR}/cmake/embed_font.cmake
  COMMENT "Embedding the font")
add_library(ambient_font STATIC ${font_table})
target_include_directories(ambient_font PUBLIC ${PROJECT_SOURCE_DIR}/src)
