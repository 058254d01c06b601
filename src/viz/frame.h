#pragma once
// Frame: a plain-data description of one picture, built from a simulation state by viz/ and
// drawn by render/. No GL here (MuJoCo's mjvScene, Dear ImGui's ImDrawData play this role).
//
// Coordinates. A Frame holds panels; each panel maps a world-space rectangle onto a pixel
// rectangle of the image (y up in world, y down in pixels). Geometry is given in the panel's
// world units unless a field says px. Widths and sizes are in pixels of the final image, so a
// builder scales them with the image size. Items are drawn in order; text always last, on top.
#include <string>
#include <variant>
#include <vector>

namespace ambient::viz {

struct Vec2 {
  float x = 0, y = 0;
};

// straight (non-premultiplied) sRGB colour, components in [0, 1]
struct Color {
  float r = 0, g = 0, b = 0, a = 1;
};

// pixel rectangle, top-left origin
struct PixelRect {
  float x = 0, y = 0, w = 0, h = 0;  // px
};

// world rectangle shown by a panel; the mapping may stretch unless the builder keeps aspect
struct WorldRect {
  double xmin = -1, xmax = 1, ymin = -1, ymax = 1;  // world units
};

// An open or closed polyline of constant width with round joins and caps, anti-aliased.
// per-vertex colours (if given, same length as points) let a trail fade out.
struct Polyline {
  std::vector<Vec2> points;         // world units
  std::vector<Color> colors;        // optional, one per point; else `color`
  Color color;
  float width_px = 1.5f;            // px
  bool closed = false;
  float dash_px = 0;                // dash length, px (0 = solid)
};

// A filled simple polygon (convex or not), anti-aliased edge.
struct Polygon {
  std::vector<Vec2> points;         // world units, either winding
  Color fill;
};

// A filled disc with an optional outline (drawn as one instanced quad).
struct Disc {
  Vec2 center;                      // world units
  float radius = 1;                 // world units, or px if radius_px
  bool radius_px = false;
  Color fill;
  Color outline{0, 0, 0, 0};
  float outline_px = 0;             // px; 0 = none
};

// One arrow of an arrow field.
struct Arrow {
  Vec2 base;                        // world units: tail of the arrow
  Vec2 dir;                         // unit vector, world frame
  Color color;
};

// Arrows of one length and style, drawn in a single instanced call.
struct ArrowField {
  std::vector<Arrow> arrows;
  float length = 0.1f;              // world units
  float shaft_px = 1.5f;            // px
  float head_px = 6.0f;             // px: head length (and width ~0.8x)
};

// Text drawn with the overlay font; pos is in world units unless pos_px.
struct Text {
  std::string text;
  Vec2 pos;
  bool pos_px = false;              // pos in image pixels (top-left origin) instead of world
  float size_px = 16;               // px: font height
  Color color;
  Vec2 anchor{0, 0};                // 0..1 of the text box: (0,0) top-left, (0.5,0.5) centre
  bool vertical = false;            // rotated 90° counter-clockwise (y-axis labels)
};

// A colour-mapped image (colour bars, heat maps), texels row 0 = top.
struct Raster {
  WorldRect where;                  // world units
  int width = 0, height = 0;        // texels
  std::vector<Color> texels;
};

using Item = std::variant<Polyline, Polygon, Disc, ArrowField, Text, Raster>;

struct Panel {
  PixelRect viewport;               // px, inside the image
  WorldRect world;
  Color background{0, 0, 0, 0};     // alpha 0 = leave the frame background
  bool clip = true;                 // clip geometry (not text) to the viewport
  std::vector<Item> items;
};

// The heads-up box (Dear ImGui window): a title line then key/value lines.
struct Overlay {
  bool visible = false;
  std::string title;
  std::vector<std::string> lines;
  Vec2 corner{0, 0};                // 0/1 per axis: which image corner it sits in
  float font_px = 18;
};

struct Frame {
  int width = 0, height = 0;        // px
  Color background{1, 1, 1, 1};
  std::vector<Panel> panels;
  Overlay overlay;
};

}  // namespace ambient::viz
