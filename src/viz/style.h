#pragma once
// Colours and sizes shared by every drawing: a palette that reads well on white and in print,
// conversions from scene colours, and the colormap for speeds.
#include <string>

#include "scene/scene_spec.h"
#include "viz/frame.h"

namespace ambient::viz {

inline Color toColor(const scene::Rgba& c) { return {c.r, c.g, c.b, c.a}; }
inline Color withAlpha(Color c, float a) { return {c.r, c.g, c.b, a}; }
// linear mix of two colours, f = 0 gives a
Color mix(const Color& a, const Color& b, float f);
// `c` at opacity `alpha` over an opaque `ground`, as an opaque colour. Strokes use this instead
// of real translucency: a translucent polyline's segments meet with visible beads, an opaque
// one's don't, and over a plain ground the two look the same.
inline Color over(const Color& c, float alpha, const Color& ground) {
  return mix(Color{ground.r, ground.g, ground.b, 1}, Color{c.r, c.g, c.b, 1}, alpha);
}

// agent i's colour: the scene's [[beanie]] color if set, else the built-in palette
Color agentColor(const scene::ViewSpec& view, int i);

// viridis, f in [0, 1]
Color viridis(float f);

namespace palette {
inline constexpr Color kInk{0.13f, 0.13f, 0.15f, 1};        // outlines, axes, text
inline constexpr Color kMuted{0.45f, 0.46f, 0.50f, 1};      // secondary text, ticks
inline constexpr Color kGrid{0.86f, 0.86f, 0.88f, 1};       // plot grid lines
inline constexpr Color kPositive{0.84f, 0.15f, 0.16f, 1};   // counter-clockwise vortices
inline constexpr Color kNegative{0.12f, 0.35f, 0.75f, 1};   // clockwise vortices
// start and end markers: white ringed in ink and ink ringed in white, so that they never read
// as an agent (whose colours are hues)
inline constexpr Color kStart{1, 1, 1, 1};                    // initial positions (ink ring)
inline constexpr Color kEnd{0.13f, 0.13f, 0.15f, 1};          // final positions (white ring)
inline constexpr Color kHighlight{0.84f, 0.15f, 0.16f, 1};    // the current point of a curve
}  // namespace palette

// Pixel sizes scale with the image: 1 "point" is height/1080 px times the scene's scale.
struct Scale {
  float px_per_pt = 1;
  float operator()(float pt) const { return pt * px_per_pt; }
};
Scale scaleFor(int height, double user_scale);

// The overlay box's font for a frame `height` px high whose scaleFor() is `px_per_pt`: 20 pt of
// the frame's own scale (height / 1080 × the scene's scale, without scaleFor's floor for thin
// lines), so that the box is the same fraction of any frame; at least 8 px, the smallest size
// that still reads (only frames under 432 px high keep a relatively larger box).
float overlayFontPx(int height, float px_per_pt);

// "t = 12.50 s" style number formatting with a fixed number of decimals
std::string fixed(double x, int decimals);

}  // namespace ambient::viz
