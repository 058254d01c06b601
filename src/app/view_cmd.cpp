// `ambient view`: the interactive session in a desktop window.
#include <cstdlib>
#include <cstdio>

#include "app/commands.h"
#include "app/errors.h"
#include "app/signals.h"
#include "scene/load_scene.h"
#include "window/view_window.h"

namespace ambient::app {
namespace {

int noDisplay(const std::string& why) {
  std::fprintf(stderr,
               "ambient: view needs a display (%s).\n"
               "  Without one, render the scene instead: ambient render SCENE -o out.mp4 (or out.png --at T);\n"
               "  or open the same session in a browser: ambient serve SCENE (docs/serve.md).\n",
               why.c_str());
  return kBadInput;
}

}  // namespace

int runView(const ViewArgs& args) {
  // a bad scene is reported as such, display or not
  scene::loadScene(args.scene, args.sets, scene::SpecUse::Frames);
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!display || !*display) && (!wayland || !*wayland)) return noDisplay("DISPLAY is not set");
  viewer::SessionOptions s;
  s.scene = args.scene;
  s.sets = args.sets;
  s.width = args.width;
  s.height = args.height;
  s.playing = !args.paused;
  s.at = args.at;
  window::WindowOptions w;
  w.exit_after = args.exit_after;
  w.screenshot = args.screenshot;
  try {
    const int code = window::runWindow(s, w);
    // SIGINT / SIGTERM closed the window: 128 + the signal, as every command
    return stopRequested() ? 128 + stopSignal() : code;
  } catch (const window::NoDisplayError& e) {
    return noDisplay(e.what());
  }
}

}  // namespace ambient::app
