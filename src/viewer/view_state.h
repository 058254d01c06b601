#pragma once
// ViewState: what the session's view keeps between frames besides ImGui's own state: which
// panels are open, the rectangle each widget took in the last frame (scripted input aims at
// them), where the panels' plots go in the picture, and the points of the drawn sweep curve.
// Plain data; the panels fill it as they draw.
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace ambient::viewer {

class VideoExport;

// which panels are open
struct PanelsShown {
  bool all = true;  // Tab hides every panel
  bool playback = true, scene = true, view = true, diagnostics = true, sweep = true, help = false;
};

struct ViewState {
  using Rect = std::array<float, 4>;  // x, y, w, h px
  PanelsShown panels;
  std::map<std::string, Rect> widgets;  // by key, as drawn in the last frame
  // the Diagnostics and the Sweep panels' windows and the plot rectangles inside them
  std::optional<Rect> plot_window, plot_rect, sweep_window, sweep_rect;
  // px of each computed sweep value's point on the last drawn curve, in sweep order
  std::vector<std::array<float, 2>> sweep_points_px;
  bool relayout = true;  // this frame lays the panels out again (the first, and after a resize)
  float ui_scale = 1;
  bool esc_quits = true;
  VideoExport* video = nullptr;  // the MP4 export the Playback panel shows and cancels

  // forgets the rectangles of the last frame (a frame notes them again)
  void clearRects() {
    widgets.clear();
    plot_window.reset();
    plot_rect.reset();
    sweep_window.reset();
    sweep_rect.reset();
  }
  // the sweep value nearest to (x, y) px on the last drawn curve, within `radius_px`
  std::optional<size_t> sweepValueAt(float x, float y, float radius_px) const {
    std::optional<size_t> best;
    float best_d2 = radius_px * radius_px;
    for (size_t i = 0; i < sweep_points_px.size(); ++i) {
      const float dx = sweep_points_px[i][0] - x, dy = sweep_points_px[i][1] - y;
      if (dx * dx + dy * dy <= best_d2) best_d2 = dx * dx + dy * dy, best = i;
    }
    return best;
  }
};

}  // namespace ambient::viewer
