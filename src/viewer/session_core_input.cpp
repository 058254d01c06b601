// The session core's input: the keys and the pointer the panels did not take, and the camera
// they move (as the [view] keys of a fixed camera).
#include <cmath>

#include "viewer/session_core.h"

namespace ambient::viewer {

bool SessionCore::shortcut(Key key) {
  switch (key) {
    case Key::Space: playback_->toggle(); break;
    case Key::Right: playback_->step(1); break;
    case Key::Left: playback_->step(-1); break;
    case Key::Home:
    case Key::R: playback_->restart(); break;
    case Key::End: playback_->seek(playback_->timeline().t_end); break;
    case Key::L: playback_->setLoop(!playback_->loop()); break;
    case Key::F: fit(); break;
    case Key::P: perturb_.on = !perturb_.on; break;
    case Key::E: fireEjection(); break;
    case Key::Escape: quit_ = esc_quits_; break;
    default: return false;
  }
  return true;
}

void SessionCore::pointer(const InputEvent& event, bool panels_have_mouse) {
  // left drag pans (perturbs, in perturb mode), the wheel zooms about the cursor, unless a
  // panel has the mouse
  if (const auto* m = std::get_if<MouseMove>(&event)) {
    if (dragging_scene_) pan(m->x - mouse_x_, m->y - mouse_y_);
    mouse_x_ = m->x;
    mouse_y_ = m->y;
    if (drag_)
      if (const auto p = viewPoint(mouse_x_, mouse_y_)) drag_->x = (*p)[0], drag_->y = (*p)[1];
  } else if (const auto* b = std::get_if<MouseButton>(&event)) {
    if (b->button == 0 && !b->down && (drag_ || fluid_press_)) perturbRelease();
    if (b->button == 0 && b->down && !panels_have_mouse && perturb_.on && perturbPress()) return;
    if (b->button == 0) dragging_scene_ = b->down && !panels_have_mouse;
  } else if (const auto* w = std::get_if<Wheel>(&event)) {
    if (!panels_have_mouse && w->dy != 0) zoom(mouse_x_, mouse_y_, std::pow(1.15, w->dy));
  }
}

// --- camera

std::optional<CameraView> SessionCore::camera() const {
  if (!shown_panel_) return std::nullopt;
  return cameraOf(*shown_panel_);
}

void SessionCore::setCamera(const CameraView& c) {
  // a camera the scene refuses (beyond the bounds of view.center, view.span) stays unchanged
  Edits next = edits_;
  for (const auto& [key, value] : cameraKeys(c)) next.set(key, value);
  (void)applyEdits(std::move(next), "view.camera", false);
}

std::optional<CameraView> SessionCore::currentCamera() const {
  // a fixed camera from the edits is ahead of the last frame (several drags between frames)
  if (!shown_panel_) return std::nullopt;
  const scene::ViewSpec& v = spec_.view;
  if (v.camera.mode == scene::CameraMode::Fixed && v.camera.span > 0)
    return CameraView{v.camera.center_x, v.camera.center_y, v.camera.span};
  return cameraOf(*shown_panel_);
}

void SessionCore::pan(float dx, float dy) {
  const auto c = currentCamera();
  if (!c || (dx == 0 && dy == 0)) return;
  setCamera(panned(*c, *shown_panel_, dx, dy));
}

void SessionCore::zoom(float x, float y, double factor) {
  const auto c = currentCamera();
  if (!c) return;
  setCamera(zoomed(*c, *shown_panel_, x, y, factor));
}

void SessionCore::fit() {
  Edits next = edits_;
  next.erase("view.center");
  next.erase("view.span");
  next.set("view.camera", "\"fit\"");
  if (const auto refused = applyEdits(std::move(next), "view.camera", false)) message_ = *refused;
}

}  // namespace ambient::viewer
