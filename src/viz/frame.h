#pragma once
// Frame: a plain-data description of one picture, built from a simulation state by viz/ and
// drawn by render/. No GL here (MuJoCo's mjvScene, Dear ImGui's ImDrawData play this role).
//
// Coordinates. A Frame holds panels; each panel maps a world-space rectangle onto a pixel
// rectangle of the image (y up in world, y down in pixels). Geometry is given in the panel's
// world units unless a field says px. Widths and sizes are in pixels of the final image, so a
// builder scales them with the image size. Items are drawn in order; text always last, on top.
//
// Order contracts. render/ (FrameBatch) reads the item order for speed; these rules say exactly
// what it does, so that a builder can rely on them and keep the fast paths:
//  1. Clear colour. When the first panel has an opaque background (alpha 1) and its viewport,
//     rounded to whole pixels, covers the whole frame, that background is the colour the
//     frame starts as (Frame::background is then unused) and no rectangle is drawn for it.
//     Every other panel with background alpha > 0 draws its rectangle, clipped to its viewport.
//  2. CPU strokes. On that first, covering panel only, the leading run of items that are each
//     a Polyline with at least 2 points, solid (dash_px 0), width_px > 0, one opaque colour
//     (color with alpha 1; or, when colors has one entry per point, all entries equal and
//     opaque) and every segment exactly along x or y in pixels goes to the CPU raster
//     (render/axis_lines.h) instead of the GPU, when the target takes background rows
//     (single-sampled). The first item that is anything else (another kind, text included, or
//     a polyline failing any condition) ends the run; it and all later items go to the GPU.
//     Pixels equal the GPU path's within one level, so put grids and borders first.
//  3. Polygon feather. A Polygon's 1 px anti-aliased edge is left out when the item right
//     after it, in the same panel, is its own outline: a closed, solid Polyline of width_px
//     >= 2.1 with exactly the same points in the same order, opaque (color alpha 1; or, when
//     colors has one entry per point, every entry alpha 1). That outline covers the edge
//     fully, so the picture is the same; any other item in between keeps the feather.
//  4. Blending. A translucent Polyline blends once per pixel however its segments overlap;
//     separate items blend over each other in order. A Polygon fill and its feather do not
//     overlap.
//  5. Culling inside render/: an open, one-colour (no per-point colours), solid Polyline of
//     more than 2 points drops each point that lies within 0.01 px of the kept segment that
//     replaces it (viz/simplify.h; the vector drawer does the same); an arrow whose direction is zero in pixels, a Polygon
//     that does not triangulate and a Raster whose texels do not match width x height are
//     not drawn. Nothing else is culled: items outside their panel cost their full price.
//  6. Text. Text items of all panels are drawn after all geometry, panel by panel in item
//     order, then the Overlay; text is never clipped to its panel.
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
