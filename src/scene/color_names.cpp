// The colour name table: CSS values for the CSS/X11 names, matplotlib's for tab10.
#include "scene/color_names.h"

#include <algorithm>
#include <cctype>

namespace ambient::scene {
namespace {

struct NamedColor {
  const char* name;
  unsigned rgb;  // 0xrrggbb
};

constexpr NamedColor kNames[] = {
    // the sixteen CSS basic colours
    {"black", 0x000000}, {"silver", 0xc0c0c0}, {"gray", 0x808080}, {"white", 0xffffff},
    {"maroon", 0x800000}, {"red", 0xff0000}, {"purple", 0x800080}, {"fuchsia", 0xff00ff},
    {"green", 0x008000}, {"lime", 0x00ff00}, {"olive", 0x808000}, {"yellow", 0xffff00},
    {"navy", 0x000080}, {"blue", 0x0000ff}, {"teal", 0x008080}, {"aqua", 0x00ffff},
    // common CSS/X11 extended names
    {"grey", 0x808080}, {"orange", 0xffa500}, {"pink", 0xffc0cb}, {"brown", 0xa52a2a},
    {"cyan", 0x00ffff}, {"magenta", 0xff00ff}, {"gold", 0xffd700}, {"indigo", 0x4b0082},
    {"violet", 0xee82ee}, {"crimson", 0xdc143c}, {"coral", 0xff7f50}, {"salmon", 0xfa8072},
    {"khaki", 0xf0e68c}, {"beige", 0xf5f5dc}, {"turquoise", 0x40e0d0}, {"tan", 0xd2b48c},
    {"orchid", 0xda70d6}, {"plum", 0xdda0dd}, {"sienna", 0xa0522d}, {"chocolate", 0xd2691e},
    {"tomato", 0xff6347}, {"firebrick", 0xb22222}, {"ivory", 0xfffff0}, {"lavender", 0xe6e6fa},
    {"wheat", 0xf5deb3}, {"darkgray", 0xa9a9a9}, {"darkgrey", 0xa9a9a9}, {"lightgray", 0xd3d3d3},
    {"lightgrey", 0xd3d3d3}, {"dimgray", 0x696969}, {"dimgrey", 0x696969},
    {"slategray", 0x708090}, {"darkred", 0x8b0000}, {"darkgreen", 0x006400},
    {"darkblue", 0x00008b}, {"darkorange", 0xff8c00}, {"lightblue", 0xadd8e6},
    {"skyblue", 0x87ceeb}, {"steelblue", 0x4682b4}, {"royalblue", 0x4169e1},
    {"forestgreen", 0x228b22}, {"seagreen", 0x2e8b57}, {"limegreen", 0x32cd32},
    // matplotlib's tab10 (its default colour cycle)
    {"tab:blue", 0x1f77b4}, {"tab:orange", 0xff7f0e}, {"tab:green", 0x2ca02c},
    {"tab:red", 0xd62728}, {"tab:purple", 0x9467bd}, {"tab:brown", 0x8c564b},
    {"tab:pink", 0xe377c2}, {"tab:gray", 0x7f7f7f}, {"tab:grey", 0x7f7f7f},
    {"tab:olive", 0xbcbd22}, {"tab:cyan", 0x17becf},
};

}  // namespace

std::optional<Rgba> namedColor(const std::string& name) {
  std::string key = name;
  for (char& c : key) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const NamedColor& n : kNames) {
    if (key != n.name) continue;
    auto channel = [&](int shift) { return static_cast<float>((n.rgb >> shift) & 0xff) / 255.0f; };
    return Rgba{channel(16), channel(8), channel(0), 1.0f};
  }
  return std::nullopt;
}

std::vector<std::string> colorNames() {
  std::vector<std::string> names;
  for (const NamedColor& n : kNames) names.emplace_back(n.name);
  return names;
}

}  // namespace ambient::scene
