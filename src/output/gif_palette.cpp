// A GIF's palette by median cut, and the mapping of pixels to it (gif_palette.h).
#include "output/gif_palette.h"

#include <algorithm>
#include <limits>
#include <numeric>

namespace ambient::output {
namespace {

constexpr int kBits = 6;                    // per channel in the histogram
constexpr uint32_t kBins = 1u << (3 * kBits);

uint32_t binOf(const uint8_t* p) {
  return (uint32_t(p[0] >> (8 - kBits)) << (2 * kBits)) | (uint32_t(p[1] >> (8 - kBits)) << kBits) |
         uint32_t(p[2] >> (8 - kBits));
}

// a non-empty bin as median cut sees it: its count and mean colour
struct Entry {
  double count;
  double mean[3];
};

// a box of entries [begin, end) of the entry list, with its squared error about its mean
struct Box {
  size_t begin, end;
  double error = 0;
  int axis = 0;  // the channel of largest spread
};

void measure(Box& box, const std::vector<Entry>& e) {
  double n = 0, s[3] = {0, 0, 0}, ss[3] = {0, 0, 0};
  for (size_t i = box.begin; i < box.end; ++i)
    for (int c = 0; c < 3; ++c) {
      s[c] += e[i].count * e[i].mean[c];
      ss[c] += e[i].count * e[i].mean[c] * e[i].mean[c];
      if (c == 0) n += e[i].count;
    }
  box.error = 0;
  double widest = -1;
  for (int c = 0; c < 3; ++c) {
    const double var = ss[c] - s[c] * s[c] / n;  // n times the variance of channel c
    box.error += var;
    if (var > widest) widest = var, box.axis = c;
  }
  if (box.end - box.begin < 2) box.error = 0;  // one bin: nothing to cut
}

uint32_t meanColor(const Box& box, const std::vector<Entry>& e) {
  double n = 0, s[3] = {0, 0, 0};
  for (size_t i = box.begin; i < box.end; ++i) {
    n += e[i].count;
    for (int c = 0; c < 3; ++c) s[c] += e[i].count * e[i].mean[c];
  }
  uint32_t rgb = 0;
  for (int c = 0; c < 3; ++c) rgb = (rgb << 8) | static_cast<uint32_t>(std::clamp(s[c] / n + 0.5, 0.0, 255.0));
  return rgb;
}

}  // namespace

ColorHistogram::ColorHistogram() : bins_(kBins) {}

void ColorHistogram::addRgb(const uint8_t* rgb, size_t pixels) {
  for (size_t i = 0; i < pixels; ++i, rgb += 3) {
    Bin& b = bins_[binOf(rgb)];
    ++b.count;
    for (int c = 0; c < 3; ++c) b.sum[c] += rgb[c];
  }
}

std::vector<uint32_t> ColorHistogram::palette(int max_colors) const {
  std::vector<Entry> entries;
  for (const Bin& b : bins_) {
    if (b.count == 0) continue;
    const double n = static_cast<double>(b.count);
    entries.push_back({n, {b.sum[0] / n, b.sum[1] / n, b.sum[2] / n}});
  }
  if (entries.empty()) return {};

  // median cut: split the box of largest squared error at the weighted median of its widest
  // channel, until there are max_colors boxes or none can be cut
  std::vector<Box> boxes{{0, entries.size()}};
  measure(boxes[0], entries);
  while (static_cast<int>(boxes.size()) < max_colors) {
    auto worst = std::max_element(boxes.begin(), boxes.end(),
                                  [](const Box& a, const Box& b) { return a.error < b.error; });
    if (worst->error <= 0) break;
    Box box = *worst;
    const int axis = box.axis;
    std::sort(entries.begin() + box.begin, entries.begin() + box.end, [axis](const Entry& a, const Entry& b) {
      return a.mean[axis] < b.mean[axis];
    });
    double total = 0;
    for (size_t i = box.begin; i < box.end; ++i) total += entries[i].count;
    double seen = 0;
    size_t cut = box.begin + 1;
    for (size_t i = box.begin; i + 1 < box.end; ++i) {
      seen += entries[i].count;
      cut = i + 1;
      if (seen >= total / 2) break;
    }
    Box low{box.begin, cut}, high{cut, box.end};
    measure(low, entries);
    measure(high, entries);
    *worst = low;
    boxes.push_back(high);
  }

  // the boxes' mean colours, in a fixed order (by colour) so the palette does not depend on
  // the order the cuts happened in
  std::vector<uint32_t> palette;
  for (const Box& b : boxes) palette.push_back(meanColor(b, entries));
  std::sort(palette.begin(), palette.end());
  palette.erase(std::unique(palette.begin(), palette.end()), palette.end());
  return palette;
}

PaletteMap::PaletteMap(std::vector<uint32_t> palette)
    : palette_(std::move(palette)), table_(size_t(1) << 24, 0xFF) {}

uint8_t PaletteMap::nearest(uint32_t rgb) const {
  const int r = int(rgb >> 16), g = int((rgb >> 8) & 0xFF), b = int(rgb & 0xFF);
  int best = 0;
  long best_d = std::numeric_limits<long>::max();
  for (size_t i = 0; i < palette_.size(); ++i) {
    const uint32_t p = palette_[i];
    const long dr = r - int(p >> 16), dg = g - int((p >> 8) & 0xFF), db = b - int(p & 0xFF);
    const long d = dr * dr + dg * dg + db * db;
    if (d < best_d) best_d = d, best = static_cast<int>(i);
  }
  return static_cast<uint8_t>(best);
}

void PaletteMap::map(const uint8_t* rgb, size_t pixels, uint8_t* indices) {
  for (size_t i = 0; i < pixels; ++i, rgb += 3) {
    const uint32_t key = (uint32_t(rgb[0]) << 16) | (uint32_t(rgb[1]) << 8) | rgb[2];
    uint8_t& slot = table_[key];
    if (slot == 0xFF) slot = nearest(key);
    indices[i] = slot;
  }
}

}  // namespace ambient::output
