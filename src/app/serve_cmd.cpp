// `ambient serve`: the interactive session in a browser (src/web).
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "app/commands.h"
#include "app/errors.h"
#include "app/signals.h"
#include "scene/load_scene.h"
#include "web/server.h"

namespace ambient::app {

int runServe(const ServeArgs& args) {
  // a bad scene or option is reported before anything is created
  scene::loadScene(args.scene, args.sets, scene::SpecUse::Frames);
  web::ServerOptions o;
  try {
    o.config.access = web::makeAccess(args.bind, args.token);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  std::error_code ec;
  std::filesystem::create_directories(args.out, ec);
  if (ec || !std::filesystem::is_directory(args.out)) throw OutputError("--out " + args.out + ": cannot create the directory");
  o.config.out_dir = std::filesystem::absolute(args.out).string();
  o.session.scene = args.scene;
  o.session.sets = args.sets;
  o.session.width = args.width;
  o.session.height = args.height;
  o.session.playing = !args.paused;
  o.session.at = args.at;
  o.session.export_dir = o.config.out_dir;
  o.session.esc_quits = false;  // the page has nothing to close
  o.port = args.port;
  o.jpeg_quality = args.quality;
  o.exit_after = args.exit_after;
  o.on_listening = [&](const std::string& url) {
    std::printf("ambient serve: %s on %s\n  open %s\n", args.scene.c_str(), o.config.access.bind.c_str(), url.c_str());
    if (!o.config.access.token.empty()) std::printf("  (the access token is required: keep the URL private)\n");
    std::printf("  exports go to %s; Ctrl-C stops\n", o.config.out_dir.c_str());
    std::fflush(stdout);
  };
  try {
    web::runServer(o);
  } catch (const std::runtime_error& e) {
    if (stopRequested()) return 128 + stopSignal();
    throw;
  }
  return stopRequested() ? 128 + stopSignal() : kOk;
}

}  // namespace ambient::app
