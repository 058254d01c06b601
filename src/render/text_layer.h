#pragma once
// TextLayer: text items and the heads-up overlay, drawn through Dear ImGui's OpenGL 3 backend
// on top of the geometry. Owns one ImGui context (no window, no ini file, fixed time step),
// so the same inputs give the same pixels. Every call that uses it makes it current and
// restores the caller's ImGui context (or none) before returning, also when it throws.
#include <vector>

#include "render/frame_batch.h"
#include "render/render_target.h"
#include "viz/frame.h"

struct ImGuiContext;
struct ImFont;

namespace ambient::render {

class TextLayer {
 public:
  // Sets up ImGui and its OpenGL 3 backend; fonts (DejaVu Sans, or ImGui's default font if it
  // cannot be read) are rasterized at the sizes frames ask for, when they first ask. The GL
  // context must be current here, in draw() and in the destructor. Throws RenderError.
  TextLayer();
  ~TextLayer();
  TextLayer(const TextLayer&) = delete;
  TextLayer& operator=(const TextLayer&) = delete;

  // where a frame's text goes: the frame fills `viewport` of a target_width x target_height
  // framebuffer
  struct Placement {
    Viewport viewport;
    int target_width = 0, target_height = 0;  // px
  };

  // Draws `texts` then the overlay into the bound framebuffer, inside the placement's
  // viewport only (text positions are frame pixels, top-left origin). Changes GL state.
  void draw(const std::vector<PlacedText>& texts, const viz::Overlay& overlay, const Placement& where);

 private:
  void load(float size_px);  // adds the font size that serves size_px, if not yet loaded
  void prepareFonts(const std::vector<PlacedText>& texts, const viz::Overlay& overlay);
  ImFont* pick(float size_px) const;  // after prepareFonts() has loaded size_px
  void addText(const PlacedText& placed);
  void addOverlay(const viz::Overlay& overlay);

  ImGuiContext* ctx_ = nullptr;
  std::vector<ImFont*> fonts_;   // one slot per kFontSizes entry, nullptr until loaded
  bool atlas_stale_ = false;     // a font was added since the atlas was built
  int width_ = 0, height_ = 0;   // px: the frame being drawn
};

}  // namespace ambient::render
