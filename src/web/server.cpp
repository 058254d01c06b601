// The listener and the three threads.
#include "web/server.h"

#include <boost/asio.hpp>

#include <unistd.h>

#include <chrono>
#include <exception>
#include <future>
#include <thread>

#include "frontend/session_thread.h"
#include "scene/load_scene.h"
#include "sim/stop.h"
#include "web/log.h"
#include "web/session_loop.h"

namespace ambient::web {
namespace {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;
using Clock = std::chrono::steady_clock;

// how long the shutdown waits for the connections to close before it stops the network thread:
// short, because SIGTERM must end serve within a second even when a peer stopped reading
constexpr std::chrono::milliseconds kCloseGrace{300};

// accepts connections while it lives; the hub's ConnectionTable lets each in, makes room for it
// or refuses it (closed at once)
class Listener : public std::enable_shared_from_this<Listener> {
 public:
  Listener(asio::io_context& io, tcp::endpoint at, Hub& hub, const ServeConfig& config)
      : acceptor_(io), hub_(hub), config_(config) {
    acceptor_.open(at.protocol());
    acceptor_.set_option(asio::socket_base::reuse_address(true));
    acceptor_.bind(at);
    acceptor_.listen(asio::socket_base::max_listen_connections);
  }
  int port() const { return acceptor_.local_endpoint().port(); }
  void accept() {
    acceptor_.async_accept([self = shared_from_this()](boost::system::error_code ec, tcp::socket socket) {
      if (ec) {
        if (ec != asio::error::operation_aborted) self->accept();
        return;
      }
      const auto peer = socket.remote_endpoint(ec);
      const uint64_t id = ec ? 0 : self->hub_.connections().admit(peer.address().to_string());
      if (id == 0) {
        socket.close(ec);
      } else {
        // frames and acks go out at once: without this, a frame's last partial segment waits
        // for the page's delayed ACK (Nagle), up to 40 ms on Linux
        socket.set_option(tcp::no_delay(true), ec);
        std::make_shared<HttpSession>(std::move(socket), self->hub_, self->config_, id)->start();
      }
      self->accept();
    });
  }
  void close() {
    boost::system::error_code ec;
    acceptor_.close(ec);
  }

 private:
  tcp::acceptor acceptor_;
  Hub& hub_;
  const ServeConfig& config_;
};

asio::ip::address addressOf(const std::string& bind) {
  boost::system::error_code ec;
  const auto a = asio::ip::make_address(bind == "localhost" ? "127.0.0.1" : bind, ec);
  if (ec) throw ListenError("--bind " + bind + ": not an IP address");
  return a;
}

}  // namespace

std::string serverUrl(const Access& access, int port) {
  char name[256] = {};
  const bool every = access.bind == "0.0.0.0" || access.bind == "::";
  const std::string bind = every && gethostname(name, sizeof name - 1) == 0 && name[0] ? std::string(name) : access.bind;
  const std::string host = bind.find(':') != std::string::npos ? "[" + bind + "]" : bind;
  return "http://" + host + ":" + std::to_string(port) + "/" + (access.token.empty() ? "" : "?token=" + access.token);
}

int runServer(const ServerOptions& o) {
  scene::loadScene(o.session.scene, o.session.sets, scene::SpecUse::Frames);  // a bad scene fails before listening
  SharedState state;
  // the hub outlives the io_context: should a peer not close in time, the handlers still
  // queued when the io_context goes hold sessions and clients, whose destructors tell the hub
  Hub hub(state, o.config.limits);
  asio::io_context io(1);
  ServeConfig config = o.config;  // the port, once bound, names the token's cookie
  std::shared_ptr<Listener> listener;
  try {
    listener = std::make_shared<Listener>(io, tcp::endpoint(addressOf(config.access.bind), static_cast<unsigned short>(o.port)),
                                          hub, config);
  } catch (const boost::system::system_error& e) {
    throw ListenError("cannot listen on " + config.access.bind + ":" + std::to_string(o.port) + ": " + e.code().message() +
                      (o.port != 0 ? " (--port 0 picks a free port)" : ""));
  }
  config.access.port = listener->port();
  listener->accept();
  const Post post = [&io, &hub](std::function<void(Hub&)> task) {
    asio::post(io, [&hub, task = std::move(task)] { task(hub); });
  };

  // the session and the encoder; an error in either stops the server and is rethrown here
  const LoopOptions loop{config.out_dir, o.jpeg_quality, 60};
  frontend::SessionThread session(
      o.session, [&](viewer::Session& s) { runSessionLoop(s, state, loop, post); },
      [&](std::exception_ptr e) {
        if (e) state.stop = true;
      });
  std::exception_ptr encoder_error;
  std::thread encoder_thread([&] {
    try {
      runEncoderLoop(state, loop, post);
    } catch (...) {
      encoder_error = std::current_exception();
      state.stop = true;
    }
  });
  // the network thread ends when nothing is left to do (every handler has completed), or
  // when stopped; a handler that throws is logged, never fatal
  std::promise<void> network_done;
  std::thread network_thread([&] {
    while (!io.stopped()) {
      try {
        io.run();
      } catch (const std::exception& e) {
        logLine(std::string("network error: ") + e.what());
      }
    }
    network_done.set_value();
  });

  // the main thread waits for the session, then announces the URL, then for a stop
  while (!session.ready() && !session.ended() && !sim::stopRequested()) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  if (session.ready() && o.on_listening) o.on_listening(serverUrl(config.access, listener->port()));
  const auto t0 = Clock::now();
  while (!state.stop && !sim::stopRequested() && !(o.stop && *o.stop)) {
    if (o.exit_after > 0 && std::chrono::duration<double>(Clock::now() - t0).count() > o.exit_after) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }

  // shutdown: the session and the encoder first (nothing is posted after them), then the
  // listener and every connection are closed on the network thread, and the network thread
  // runs until their handlers have all completed: the close frames and the last answers go
  // out, and every session and client is gone before the hub is
  state.stop = true;
  session.join();
  encoder_thread.join();
  asio::post(io, [&] {
    listener->close();
    hub.closeAll();
    hub.connections().closeAll();
  });
  // a peer that never answers the close (it stopped reading) is not waited for past this
  if (network_done.get_future().wait_for(kCloseGrace) == std::future_status::ready) {
    logLine("stopped: every connection closed");
  } else {
    logLine("stopped with connections that did not close within " + std::to_string(kCloseGrace.count()) + " ms");
    io.stop();
  }
  network_thread.join();
  hub.framePng().join();  // (after a stop: a PNG still being encoded posts to the stopped io_context)
  if (session.error()) std::rethrow_exception(session.error());
  if (encoder_error) std::rethrow_exception(encoder_error);
  return 0;
}

}  // namespace ambient::web
