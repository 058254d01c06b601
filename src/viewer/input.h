#pragma once
// Input events a front-end hands the session (a GLFW window, a web page, a test script).
// Positions are in pixels of the session's image, top-left origin: a front-end with a HiDPI
// display scales its cursor from window to framebuffer pixels before sending it.
#include <cstdint>
#include <variant>

#include "viewer/keys.h"  // Key

namespace ambient::viewer {

struct MouseMove {
  float x = 0, y = 0;  // px of the image
};
struct MouseButton {
  int button = 0;      // 0 left, 1 right, 2 middle
  bool down = false;
};
struct Wheel {
  float dx = 0, dy = 0;  // notches; dy > 0 scrolls up (zooms in)
};
struct KeyEvent {
  Key key = Key::Space;
  bool down = false;
};
struct Modifiers {
  bool ctrl = false, shift = false, alt = false, super = false;
};
struct TextInput {
  uint32_t codepoint = 0;  // Unicode
};
struct Resize {
  int width = 0, height = 0;  // px of the image to render (the framebuffer's size)
  float ui_scale = 1;         // panel and font scale (the display's content scale)
};

using InputEvent = std::variant<MouseMove, MouseButton, Wheel, KeyEvent, Modifiers, TextInput, Resize>;

}  // namespace ambient::viewer
