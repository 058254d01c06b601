# Runs at build time (cmake -P): embeds the TTF font FONT as a byte array in OUTPUT, so text
# renders the same on every machine (no dependence on the system's font package) and the binary
# runs from any directory.
file(READ ${FONT} hex HEX)
string(LENGTH "${hex}" hex_length)
math(EXPR size "${hex_length} / 2")
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," bytes "${hex}")
file(WRITE ${OUTPUT}.tmp
"// generated from assets/fonts by cmake/embed_font.cmake; do not edit\n"
"#include \"font/embedded_font.h\"\n"
"namespace ambient::font {\n"
"namespace {\nconst unsigned char kFont[] = {${bytes}};\n}  // namespace\n"
"const unsigned char* embeddedFontData() { return kFont; }\n"
"int embeddedFontSize() { return ${size}; }\n"
"}  // namespace ambient::font\n")
file(COPY_FILE ${OUTPUT}.tmp ${OUTPUT} ONLY_IF_DIFFERENT)
