#pragma once
// `ambient serve`: the interactive session of `ambient view` in a browser. Three threads: the
// network (Boost.Beast on one io_context: listener, HTTP, WebSockets, the hub), the session
// (viewer::Session rendering off-screen through OSMesa) and the JPEG encoder. runServer
// returns when a stop is requested (SIGINT/SIGTERM through sim/stop.h, or exit_after).
#include <atomic>
#include <functional>
#include <stdexcept>
#include <string>

#include "viewer/session.h"
#include "web/http_session.h"

namespace ambient::web {

struct ServerOptions {
  viewer::SessionOptions session;  // its export_dir is the output directory
  ServeConfig config;
  int port = 8080;                 // 0: any free port
  int jpeg_quality = 85;
  double exit_after = 0;           // s, then stop (0: until a signal)
  const std::atomic<bool>* stop = nullptr;  // set: stop (an in-process server: the benchmark)
  // called once listening, with the URL to open (the token in it)
  std::function<void(const std::string& url)> on_listening;
};

// The URL of a server: http://ADDR:PORT/ with ?token=... when it needs one. For a bind to
// every address (0.0.0.0, ::), ADDR is the machine's host name, which other machines can open.
std::string serverUrl(const Access& access, int port);

// The address cannot be listened on (in use, not this machine's): a bad option, not a failure
// of the server.
struct ListenError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Serves until a stop is requested; returns 0. Throws scene::SceneError (a bad scene, before
// it listens), ListenError (the address cannot be bound) and render::RenderError.
int runServer(const ServerOptions& options);

}  // namespace ambient::web
