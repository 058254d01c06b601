// The window loop beside the session thread (frontend/: the loop, the inbox, the slot).
#include "window/view_window.h"

#include <GLFW/glfw3.h>

#include <atomic>
#include <chrono>
#include <exception>
#include <optional>

#include "frontend/inbox.h"
#include "frontend/latest_slot.h"
#include "frontend/session_loop.h"
#include "frontend/session_thread.h"
#include "image/png.h"
#include "sim/stop.h"
#include "window/glfw_input.h"
#include "window/window_gl.h"

namespace ambient::window {
namespace {

using Clock = std::chrono::steady_clock;

// what the window sends the session thread and what it gets back (latest wins)
struct Exchange {
  frontend::Inbox<viewer::InputEvent> events;
  frontend::LatestSlot<image::Image> image;
  std::atomic<bool> quit{false};  // either side asks the other to stop
};

// the session thread's hooks: an event goes to the session, a picture to the window, whose
// wait it wakes; Esc in the session ends both
frontend::LoopHooks<viewer::InputEvent> windowHooks(Exchange& x) {
  frontend::LoopHooks<viewer::InputEvent> hooks;
  hooks.apply = [](viewer::Session& session, viewer::InputEvent& e) { session.handle(e); };
  hooks.present = [&x](viewer::Session&, const image::Image& img) {
    x.image.put(img);
    glfwPostEmptyEvent();
  };
  hooks.after = [&x](viewer::Session& session, Clock::time_point) {
    if (session.quitRequested()) x.quit = true;
  };
  return hooks;
}

}  // namespace

int runWindow(const viewer::SessionOptions& session_options, const WindowOptions& options) {
  // a bad scene fails before any window opens
  scene::loadScene(session_options.scene, session_options.sets, scene::SpecUse::Frames);
  if (!glfwInit()) throw NoDisplayError("no display to open a window on");
  struct Terminate {
    ~Terminate() { glfwTerminate(); }
  } terminate;
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(session_options.width, session_options.height, "ambient view", nullptr, nullptr);
  if (!window) throw NoDisplayError("the display refused to open a window");
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  WindowGl gl;

  // the session renders at the framebuffer's size (HiDPI: larger than the window's)
  Exchange x;
  GlfwInput input(window, [&x](const viewer::InputEvent& e) { x.events.push(e); });
  viewer::SessionOptions so = session_options;
  const viewer::Resize size = input.currentSize();
  so.width = size.width;
  so.height = size.height;
  so.ui_scale = size.ui_scale;
  // about 60 frames a second at most; an error there ends the window too
  frontend::SessionThread session(
      so, [&x](viewer::Session& s) { frontend::runLoop(s, x.events, x.quit, 60, windowHooks(x)); },
      [&x](std::exception_ptr) {
        x.quit = true;
        glfwPostEmptyEvent();
      });

  // the wait returns at least every 50 ms, so a stop request (SIGINT/SIGTERM, sim/stop.h) is
  // seen within that: the handler only sets a flag, and no X event comes with it
  const auto t0 = Clock::now();
  image::Image shown;
  while (!x.quit && !glfwWindowShouldClose(window) && !sim::stopRequested()) {
    glfwWaitEventsTimeout(0.05);
    if (options.exit_after > 0 && std::chrono::duration<double>(Clock::now() - t0).count() > options.exit_after) break;
    std::optional<image::Image> fresh = x.image.take();
    if (!fresh) continue;
    shown = std::move(*fresh);
    int fb_w = 0, fb_h = 0;
    glfwGetFramebufferSize(window, &fb_w, &fb_h);
    gl.show(shown.rgba.data(), shown.width, shown.height, fb_w, fb_h);
    glfwSwapBuffers(window);
  }
  x.quit = true;
  session.join();
  glfwDestroyWindow(window);
  if (session.error()) std::rethrow_exception(session.error());
  // stopped by a signal: nothing more is written
  if (sim::stopRequested()) return 0;
  if (!options.screenshot.empty() && !shown.empty()) image::writePng(shown, options.screenshot);
  return 0;
}

}  // namespace ambient::window
