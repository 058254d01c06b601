// The server's shutdown (src/web/server.cpp) is orderly: with a page's WebSocket open and an
// HTTP connection waiting for its request, a stop closes both from the server (the page gets
// a close frame saying the server goes away; the idle connection its end of stream) and the
// network thread ends because every handler has completed, not because it was stopped with
// handlers still queued: the log says "every connection closed".
#include <gtest/gtest.h>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

#include "web/server.h"

namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace websocket = beast::websocket;
using namespace ambient;

TEST(ServeShutdown, AStopClosesEveryConnectionAndAwaitsItsHandlers) {
  const std::filesystem::path out = std::filesystem::temp_directory_path() / ("ambient_serve_shutdown_" + std::to_string(::getpid()));
  std::filesystem::create_directories(out);
  web::ServerOptions o;
  o.session.scene = std::string(AMBIENT_SOURCE_DIR) + "/scenes/beanie_passive.toml";
  o.session.width = 320;
  o.session.height = 180;
  o.session.playing = false;
  o.session.export_dir = out.string();
  o.config.out_dir = out.string();
  o.config.access = web::makeAccess("127.0.0.1", "");
  o.config.names = web::localNames("127.0.0.1", {}, {});
  o.port = 0;
  std::atomic<bool> stop{false};
  std::atomic<int> port{0};
  o.stop = &stop;
  o.on_listening = [&](const std::string& url) { port = std::stoi(url.substr(url.rfind(':') + 1)); };

  testing::internal::CaptureStderr();
  int rc = -1;
  std::thread server([&] { rc = web::runServer(o); });
  for (int i = 0; i < 1200 && port == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_NE(port.load(), 0) << "the server did not start listening";
  const asio::ip::tcp::endpoint at(asio::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port.load()));

  // a page: its socket, the hello read, then a reader that takes frames until the close
  asio::io_context io;
  websocket::stream<asio::ip::tcp::socket> ws(io);
  ws.next_layer().connect(at);
  ws.handshake("127.0.0.1", "/ws?token=" + o.config.access.token);
  beast::flat_buffer buffer;
  ws.read(buffer);
  EXPECT_NE(beast::buffers_to_string(buffer.data()).find("\"type\":\"hello\""), std::string::npos);
  beast::error_code ws_end;
  std::thread reader([&] {
    for (;;) {
      buffer.consume(buffer.size());
      ws.read(buffer, ws_end);
      if (ws_end) return;
    }
  });
  // an HTTP connection that sends nothing: it waits for its request's header
  asio::ip::tcp::socket idle(io);
  idle.connect(at);

  stop = true;
  server.join();
  reader.join();
  const std::string log = testing::internal::GetCapturedStderr();
  EXPECT_EQ(rc, 0);
  EXPECT_EQ(ws_end, websocket::error::closed) << ws_end.message();
  EXPECT_EQ(ws.reason().code, websocket::close_code::going_away);
  char byte = 0;
  beast::error_code idle_end;
  idle.read_some(asio::buffer(&byte, 1), idle_end);
  EXPECT_EQ(idle_end, asio::error::eof) << idle_end.message();
  EXPECT_NE(log.find("stopped: every connection closed"), std::string::npos) << log;
  EXPECT_EQ(log.find("did not close"), std::string::npos) << log;
  std::filesystem::remove_all(out);
}

}  // namespace
