#pragma once
// `ambient view`'s window: GLFW on this (the main) thread for events and for showing images;
// the session on a thread of its own, which owns the OSMesa context, simulates through its
// worker and renders. Only events and finished images cross between the two.
#include <stdexcept>
#include <string>

#include "viewer/session.h"

namespace ambient::window {

// There is no display to open a window on (no DISPLAY, or GLFW cannot initialise).
class NoDisplayError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct WindowOptions {
  double exit_after = 0;      // s of wall time, then close (0 = run until closed): tests
  std::string screenshot;     // write the session's last image here as PNG on exit
};

// Opens the window, runs until it is closed (or Esc, or exit_after, or a stop request:
// sim/stop.h, then without the screenshot) and returns 0.
// Throws NoDisplayError, scene::SceneError (before the window opens) and render::RenderError.
int runWindow(const viewer::SessionOptions& session, const WindowOptions& options);

}  // namespace ambient::window
