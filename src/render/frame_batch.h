#pragma once
// FrameBatch: a Frame flattened into per-kind instance arrays plus an ordered list of draw
// commands (no GL calls here). Consecutive items of one kind in one panel share a command.
#include <vector>

#include "render/axis_lines.h"
#include "render/gl_wrap.h"
#include "viz/frame.h"

namespace ambient::render {

// world -> GL pixels (x right, y up from the image bottom) for one panel
struct PanelMap {
  double sx = 1, sy = 1, ox = 0, oy = 0;   // gl = world * s + o
  int image_height = 0;                     // px
  PanelMap(const viz::Panel& panel, int image_height);
  viz::Vec2 gl(viz::Vec2 w) const;
  // image pixels with a top-left origin (what text uses)
  viz::Vec2 topLeft(viz::Vec2 w) const;
};

enum class Pass { kFill, kCapsule, kDisc, kArrow, kRaster, kClearStencil };

struct Command {
  Pass pass;
  int first = 0, count = 0;                // records (vertices for kFill, instances otherwise)
  gl::Stencil stencil = gl::Stencil::kOff;
  int ref = 0;                             // stencil reference, 1..255
  int scissor[4] = {0, 0, -1, -1};         // GL px x, y, w, h; w < 0 = off
  int raster = -1;                         // index into FrameBatch::rasters
};

struct RasterItem {
  int width = 0, height = 0;               // texels
  std::vector<unsigned char> rgba;         // straight, row 0 = top
  float rect[4] = {0, 0, 0, 0};            // GL px: left, bottom, right, top
};

// a text item resolved to image pixels (top-left origin)
struct PlacedText {
  const viz::Text* text = nullptr;
  viz::Vec2 pos;                           // px, top-left origin
};

// record sizes in floats, matching the shaders' attribute layouts
inline constexpr int kCapsuleFloats = 16;  // ends, colour a, colour b, style
inline constexpr int kDiscFloats = 12;     // shape, fill, outline
inline constexpr int kArrowFloats = 12;    // frame, size, colour
inline constexpr int kFillFloats = 6;      // position, colour

class FrameBatch {
 public:
  // Rebuilds everything from `frame`, reusing the arrays' storage. The commands of every
  // batch must be run, in order, on one GL context: stencil references continue from the
  // previous batch (nextStencilRef).
  void build(const viz::Frame& frame);

  // The stencil buffer may hold any values (a new, resized or foreign buffer, another
  // viewport): the next build clears it before its first mark, as the first build does.
  void forgetStencil() { stencil_ref_ = 255; }

  std::vector<float> capsules, discs, arrows, fills;
  std::vector<RasterItem> rasters;
  std::vector<Command> commands;
  std::vector<PlacedText> texts;
  viz::Color clear_color;                  // what the frame starts as (straight sRGB)
  // opaque axis-aligned strokes that come first on a frame-covering panel, for the CPU
  // (AxisLineRaster) instead of capsules when cpu_axis_lines is set
  std::vector<AxisLine> axis_lines;
  bool cpu_axis_lines = true;

 private:
  void addPanelBackground(const viz::Panel& panel);
  void addPolyline(const viz::Polyline& line, const PanelMap& map);
  bool addAxisLines(const viz::Polyline& line, const PanelMap& map);
  // feather: the 1 px anti-aliased edge, left out where an outline hides it
  void addPolygon(const viz::Polygon& poly, const PanelMap& map, bool feather);
  void addDisc(const viz::Disc& disc, const PanelMap& map);
  void addArrows(const viz::ArrowField& field, const PanelMap& map);
  void addRaster(const viz::Raster& raster, const PanelMap& map);
  void push(Pass pass, int first, int count, gl::Stencil stencil = gl::Stencil::kOff,
            int ref = 0);
  int nextStencilRef();
  void pushCapsule(viz::Vec2 a, viz::Vec2 b, const viz::Color& ca, const viz::Color& cb,
                   float arc, float half_width, float dash);

  int height_ = 0;
  int scissor_[4] = {0, 0, -1, -1};
  int stencil_ref_ = 255;                  // last stencil reference used, 1..255
  std::vector<viz::Vec2> scratch_;
  std::vector<int> kept_;                  // indices into scratch_ a polyline draws
};

}  // namespace ambient::render
