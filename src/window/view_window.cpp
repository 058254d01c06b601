// The window loop and the session thread.
#include "window/view_window.h"

#include <GLFW/glfw3.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "image/png.h"
#include "sim/stop.h"
#include "window/glfw_input.h"
#include "window/window_gl.h"

namespace ambient::window {
namespace {

using Clock = std::chrono::steady_clock;

// what the two threads share: events one way, the newest image the other (latest wins)
struct Exchange {
  std::mutex mutex;
  std::vector<viewer::InputEvent> events;
  image::Image image;
  bool fresh = false;            // an image the window has not shown yet
  std::atomic<bool> quit{false}; // either side asks the other to stop
  std::exception_ptr error;
};

// the session thread: events in, tick, render, image out; about 60 frames a second at most
void sessionLoop(const viewer::SessionOptions& options, Exchange& x, std::atomic<bool>& started) {
  try {
    viewer::Session session(options);
    started = true;
    auto last = Clock::now();
    while (!x.quit) {
      std::vector<viewer::InputEvent> events;
      {
        std::lock_guard lock(x.mutex);
        events.swap(x.events);
      }
      for (const auto& e : events) session.handle(e);
      const auto now = Clock::now();
      session.tick(std::chrono::duration<double>(now - last).count());
      last = now;
      // nothing new (paused, no input, the run complete): no frame
      if (!session.needsRender()) {
        std::this_thread::sleep_until(now + std::chrono::milliseconds(16));
        continue;
      }
      const image::Image& img = session.render();
      {
        std::lock_guard lock(x.mutex);
        x.image = img;
        x.fresh = true;
      }
      glfwPostEmptyEvent();  // wakes the window's wait
      if (session.quitRequested()) x.quit = true;
      std::this_thread::sleep_until(now + std::chrono::milliseconds(16));
    }
  } catch (...) {
    std::lock_guard lock(x.mutex);
    x.error = std::current_exception();
    x.quit = true;
  }
  started = true;
  glfwPostEmptyEvent();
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
  GlfwInput input(window, [&x](const viewer::InputEvent& e) {
    std::lock_guard lock(x.mutex);
    x.events.push_back(e);
  });
  viewer::SessionOptions so = session_options;
  const viewer::Resize size = input.currentSize();
  so.width = size.width;
  so.height = size.height;
  so.ui_scale = size.ui_scale;
  std::atomic<bool> started{false};
  std::thread session([&] { sessionLoop(so, x, started); });

  // the wait returns at least every 50 ms, so a stop request (SIGINT/SIGTERM, sim/stop.h) is
  // seen within that: the handler only sets a flag, and no X event comes with it
  const auto t0 = Clock::now();
  image::Image shown;
  while (!x.quit && !glfwWindowShouldClose(window) && !sim::stopRequested()) {
    glfwWaitEventsTimeout(0.05);
    if (options.exit_after > 0 && std::chrono::duration<double>(Clock::now() - t0).count() > options.exit_after) break;
    {
      std::lock_guard lock(x.mutex);
      if (!x.fresh) continue;
      shown.width = x.image.width;
      shown.height = x.image.height;
      shown.rgba.swap(x.image.rgba);
      x.fresh = false;
    }
    int fb_w = 0, fb_h = 0;
    glfwGetFramebufferSize(window, &fb_w, &fb_h);
    gl.show(shown.rgba.data(), shown.width, shown.height, fb_w, fb_h);
    glfwSwapBuffers(window);
  }
  x.quit = true;
  session.join();
  glfwDestroyWindow(window);
  if (x.error) std::rethrow_exception(x.error);
  // stopped by a signal: nothing more is written
  if (sim::stopRequested()) return 0;
  if (!options.screenshot.empty() && !shown.empty()) image::writePng(shown, options.screenshot);
  return 0;
}

}  // namespace ambient::window
