#pragma once
// TextLayer: text items and the heads-up overlay, drawn through Dear ImGui's OpenGL 3 backend
// on top of the geometry. Owns one ImGui context (no window, no ini file, fixed time step),
// so the same inputs give the same pixels.
#include <vector>

#include "render/frame_batch.h"
#include "viz/frame.h"

struct ImGuiContext;
struct ImFont;

namespace ambient::render {

class TextLayer {
 public:
  // Builds the font atlas (DejaVuSans at several sizes; ImGui's default font if missing) and
  // the backend's GL objects. The GL context must be current. Throws RenderError.
  TextLayer(int width, int height);
  ~TextLayer();
  TextLayer(const TextLayer&) = delete;
  TextLayer& operator=(const TextLayer&) = delete;

  // Draws `texts` then the overlay into the bound framebuffer. Changes GL state.
  void draw(const std::vector<PlacedText>& texts, const viz::Overlay& overlay);

  // True when DejaVuSans was found (false: ImGui's built-in bitmap font).
  bool hasTrueTypeFont() const { return truetype_; }

 private:
  ImFont* pick(float size_px) const;
  void addText(const PlacedText& placed);
  void addOverlay(const viz::Overlay& overlay);

  ImGuiContext* ctx_ = nullptr;
  std::vector<ImFont*> fonts_;   // ascending pixel sizes
  int width_, height_;           // px
  bool truetype_ = false;
};

}  // namespace ambient::render
