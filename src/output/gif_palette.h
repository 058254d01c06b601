#pragma once
// The palette of a GIF: every frame's colours counted into one histogram, cut into at most 255
// colours where they differ most (median cut on the boxes of largest squared error, as Wu's
// and FFmpeg's palettegen do), and each pixel then mapped to its nearest palette colour
// without dithering: flat graphics (lines, text, plates on one background) keep their exact
// colours and no noise crawls over still areas from frame to frame. No FFmpeg in this header.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ambient::output {

// colours counted in bins of 6 bits per channel, each bin keeping the sum of its exact colours
class ColorHistogram {
 public:
  ColorHistogram();
  // `pixels` RGB triples (3 bytes each)
  void addRgb(const uint8_t* rgb, size_t pixels);
  // at most `max_colors` colours (0xRRGGBB), the bins' count-weighted means; fewer when the
  // frames have fewer bins; deterministic
  std::vector<uint32_t> palette(int max_colors) const;

 private:
  struct Bin {
    uint64_t count = 0;
    uint64_t sum[3] = {0, 0, 0};
  };
  std::vector<Bin> bins_;  // 2^18
};

// each exact colour's nearest palette entry (squared RGB distance), found once and kept in a
// table of every 24-bit colour (16 MiB)
class PaletteMap {
 public:
  explicit PaletteMap(std::vector<uint32_t> palette);
  // `pixels` RGB triples -> palette indices
  void map(const uint8_t* rgb, size_t pixels, uint8_t* indices);
  const std::vector<uint32_t>& palette() const { return palette_; }

 private:
  uint8_t nearest(uint32_t rgb) const;
  std::vector<uint32_t> palette_;
  std::vector<uint8_t> table_;  // 0xFF: not looked up yet (the palette has at most 255 entries)
};

}  // namespace ambient::output
