// Palette, colormap and number formatting.
#include "viz/style.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace ambient::viz {
namespace {

// Tableau-10-like, ordered so that neighbours differ in hue and lightness
constexpr std::array<Color, 8> kAgents = {{
    {0.12f, 0.47f, 0.71f, 1}, {0.90f, 0.42f, 0.05f, 1}, {0.17f, 0.63f, 0.17f, 1},
    {0.58f, 0.40f, 0.74f, 1}, {0.84f, 0.15f, 0.16f, 1}, {0.55f, 0.34f, 0.29f, 1},
    {0.89f, 0.47f, 0.76f, 1}, {0.09f, 0.75f, 0.81f, 1},
}};

// viridis sampled at 9 points, interpolated linearly
constexpr std::array<Color, 9> kViridis = {{
    {0.267f, 0.005f, 0.329f, 1}, {0.283f, 0.141f, 0.458f, 1}, {0.254f, 0.265f, 0.530f, 1},
    {0.207f, 0.372f, 0.553f, 1}, {0.164f, 0.471f, 0.558f, 1}, {0.128f, 0.567f, 0.551f, 1},
    {0.135f, 0.659f, 0.518f, 1}, {0.477f, 0.821f, 0.318f, 1}, {0.993f, 0.906f, 0.144f, 1},
}};

}  // namespace

Color mix(const Color& a, const Color& b, float f) {
  return {a.r + (b.r - a.r) * f, a.g + (b.g - a.g) * f, a.b + (b.b - a.b) * f,
          a.a + (b.a - a.a) * f};
}

Color agentColor(const scene::ViewSpec& view, int i) {
  if (i < static_cast<int>(view.palette.size()) && view.palette[i].r >= 0)
    return toColor(view.palette[i]);
  return kAgents[static_cast<size_t>(i) % kAgents.size()];
}

Color viridis(float f) {
  f = std::clamp(f, 0.0f, 1.0f) * (kViridis.size() - 1);
  const size_t i = std::min(static_cast<size_t>(f), kViridis.size() - 2);
  return mix(kViridis[i], kViridis[i + 1], f - static_cast<float>(i));
}

Scale scaleFor(int height, double user_scale) {
  // thin lines and small text stay legible on small images (golden tests, thumbnails)
  return Scale{static_cast<float>(std::max(height / 1080.0, 0.5) * user_scale)};
}

float overlayFontPx(int height, float px_per_pt) {
  // px_per_pt = max(height / 1080, 0.5) × the scene's scale: take the scale back out
  const double frame = height / 1080.0, user_scale = px_per_pt / std::max(frame, 0.5);
  return static_cast<float>(std::max(20 * frame * user_scale, 8.0));
}

std::string fixed(double x, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, x == 0 ? 0.0 : x);  // no "-0.00"
  std::string s = buf;
  if (s.find_first_not_of("-0.") == std::string::npos && s[0] == '-') s.erase(0, 1);
  return s;
}

}  // namespace ambient::viz
