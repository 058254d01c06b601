#pragma once
// DejaVu Sans (assets/fonts/DejaVuSans.ttf), embedded at build time (cmake/embed_font.cmake).

namespace ambient::render {

const unsigned char* embeddedFontData();
int embeddedFontSize();  // bytes

}  // namespace ambient::render
