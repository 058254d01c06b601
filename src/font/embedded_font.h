#pragma once
// DejaVu Sans (assets/fonts/DejaVuSans.ttf), embedded at build time (cmake/embed_font.cmake),
// and the pixel sizes the PNG text path rasterizes it at. Shared by the GL text layer and the
// vector (PDF/SVG) writer, which places its text where the PNG's is.

namespace ambient::font {

const unsigned char* embeddedFontData();
int embeddedFontSize();  // bytes

// The sizes (px) Dear ImGui loads the font at; a text of size_px is drawn with the smallest
// loaded size not below it (the largest for anything bigger), scaled down. Its baseline
// depends on that size (ImGui rounds the ascent in the loaded size's pixels).
inline constexpr float kLoadedSizes[] = {13, 18, 24, 32, 44, 64};

// the loaded size that serves size_px (px)
inline float loadedSizeFor(float size_px) {
  for (float s : kLoadedSizes)
    if (s >= size_px - 0.01f) return s;
  return kLoadedSizes[sizeof(kLoadedSizes) / sizeof(kLoadedSizes[0]) - 1];
}

}  // namespace ambient::font
