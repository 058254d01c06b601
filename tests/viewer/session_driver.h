#pragma once
// Scripted input for session tests: frames, clicks, keys and typing as a front-end sends them.
#include <string>

#include "image/image.h"
#include "session_core/core_driver.h"
#include "viewer/session.h"

namespace ambient::viewer::testing {

// n frames of dt seconds of wall time each
inline const image::Image& frames(Session& s, int n, double dt = 1.0 / 30) {
  for (int i = 1; i < n; ++i) {
    s.tick(dt);
    s.render();
  }
  s.tick(dt);
  return s.render();
}

inline void key(Session& s, Key k) {
  s.handle(KeyEvent{k, true});
  frames(s, 1);
  s.handle(KeyEvent{k, false});
  frames(s, 1);
}

inline void moveTo(Session& s, float x, float y) {
  s.handle(MouseMove{x, y});
  frames(s, 1);
}

// a left click at the centre of the widget `key` (Ctrl held if asked)
inline bool clickWidget(Session& s, const std::string& widget, bool ctrl = false) {
  const auto r = s.widget(widget);
  if (!r) return false;
  moveTo(s, (*r)[0] + 0.5f * (*r)[2], (*r)[1] + 0.5f * (*r)[3]);
  if (ctrl) s.handle(Modifiers{true, false, false, false});
  s.handle(MouseButton{0, true});
  frames(s, 1);
  s.handle(MouseButton{0, false});
  frames(s, 1);
  if (ctrl) s.handle(Modifiers{});
  frames(s, 1);
  return true;
}

// a left-button drag of the widget `key` from its centre by dx px; with release = false the
// button stays held (the caller releases it)
inline bool dragWidget(Session& s, const std::string& widget, float dx, bool release = true) {
  const auto r = s.widget(widget);
  if (!r) return false;
  const float x = (*r)[0] + 0.5f * (*r)[2], y = (*r)[1] + 0.5f * (*r)[3];
  moveTo(s, x, y);
  s.handle(MouseButton{0, true});
  frames(s, 2);
  moveTo(s, x + dx, y);
  if (!release) return true;
  s.handle(MouseButton{0, false});
  frames(s, 2);
  return true;
}

inline void type(Session& s, const std::string& text) {
  for (char c : text) s.handle(TextInput{static_cast<uint32_t>(c)});
  frames(s, 1);
}

// Ctrl+click a field, type a value and press Enter, as a user types into a panel
inline bool typeInto(Session& s, const std::string& widget, const std::string& value) {
  if (!clickWidget(s, widget, true)) return false;
  type(s, value);
  key(s, Key::Enter);
  return true;
}

// the index of the `simulate` column `name` in the session's rows, or -1
inline int column(const Session& s, const std::string& name) {
  for (size_t i = 0; i < s.columns().size(); ++i)
    if (s.columns()[i] == name) return static_cast<int>(i);
  return -1;
}

inline bool sameImage(const image::Image& a, const image::Image& b) {
  return a.width == b.width && a.height == b.height && a.rgba == b.rgba;
}

inline long differingPixels(const image::Image& a, const image::Image& b) {
  long n = 0;
  for (size_t i = 0; i + 3 < a.rgba.size() && i + 3 < b.rgba.size(); i += 4)
    if (a.rgba[i] != b.rgba[i] || a.rgba[i + 1] != b.rgba[i + 1] || a.rgba[i + 2] != b.rgba[i + 2]) ++n;
  return n;
}

}  // namespace ambient::viewer::testing
