// `ambient serve`: the interactive session in a browser (src/web).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "app/commands.h"
#include "app/errors.h"
#include "app/signals.h"
#include "scene/load_scene.h"
#include "web/request_guard.h"
#include "web/server.h"

namespace ambient::app {

namespace {

// the token the user gave: --token, else --token-file, else AMBIENT_SERVE_TOKEN (ignored with
// --no-token); "" for none. A bad one is refused with where it came from.
std::string givenToken(const ServeArgs& args) {
  if (!args.token.empty() && !args.token_file.empty()) throw std::invalid_argument("--token and --token-file: give one of them");
  const char* env = std::getenv(web::kTokenEnv);
  const auto [token, from] = !args.token.empty()        ? std::pair{args.token, std::string("--token")}
                             : !args.token_file.empty() ? std::pair{web::readTokenFile(args.token_file), "--token-file " + args.token_file}
                             : env && *env && !args.no_token ? std::pair{std::string(env), std::string(web::kTokenEnv)}
                                                             : std::pair{std::string(), std::string()};
  if (const std::string why = token.empty() ? "" : web::checkToken(token); !why.empty()) throw std::invalid_argument(from + ": " + why);
  return token;
}

}  // namespace

int runServe(const ServeArgs& args) {
  // a bad scene or option is reported before anything is created
  scene::loadScene(args.scene, args.sets, scene::SpecUse::Frames);
  web::ServerOptions o;
  try {
    o.config.access = web::makeAccess(args.bind, givenToken(args), args.no_token);
    for (const std::string& origin : args.allow_origins)
      if (const std::string why = web::checkOrigin(origin); !why.empty()) throw std::invalid_argument(why);
    for (const std::string& host : args.allow_hosts)
      if (web::hostName(host).empty() || host.find(':') != std::string::npos)
        throw std::invalid_argument("--allow-host " + host + ": not a host name or IPv4 address (no port)");
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  o.config.names = web::localNames(args.bind, args.allow_hosts, args.allow_origins);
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
  o.session.front_end = "ambient serve";
  o.port = args.port;
  o.jpeg_quality = args.quality;
  o.exit_after = args.exit_after;
  if (args.no_token)
    std::fprintf(stderr, "ambient serve: warning: --no-token: anyone who reaches %s:%d, other users of this machine "
                         "included, can drive this session and write into %s\n",
                 args.bind.c_str(), args.port, o.config.out_dir.c_str());
  o.on_listening = [&](const std::string& url) {
    std::printf("ambient serve: %s on %s\n  open %s\n", args.scene.c_str(), o.config.access.bind.c_str(), url.c_str());
    if (!o.config.access.token.empty()) std::printf("  (the URL holds the access token: keep it private)\n");
    std::printf("  exports go to %s; Ctrl-C stops\n", o.config.out_dir.c_str());
    std::fflush(stdout);
  };
  try {
    web::runServer(o);
  } catch (const web::ListenError& e) {
    throw UsageError(e.what());
  } catch (const std::runtime_error& e) {
    if (stopRequested()) return 128 + stopSignal();
    throw;
  }
  return stopRequested() ? 128 + stopSignal() : kOk;
}

}  // namespace ambient::app
