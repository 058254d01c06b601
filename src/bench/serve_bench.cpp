// The serve benchmark: an in-process server, a Beast WebSocket client, wall-clock times.
#include "bench/serve_bench.h"

#include <unistd.h>

#include <utility>  // before Asio: Boost 1.74's awaitable.hpp uses std::exchange

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>

#include <algorithm>
#include <cstdlib>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <stdexcept>
#include <thread>
#include <vector>

#include "web/server.h"

namespace ambient::web {
namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace websocket = beast::websocket;
using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// the ping a binary frame answers (header bytes 4..7, ws_client.h), or -1 for a text message
long frameAck(const beast::flat_buffer& b, bool binary) {
  if (!binary || b.size() < 16) return -1;
  const auto* p = static_cast<const unsigned char*>(b.data().data());
  return long(p[4]) | long(p[5]) << 8 | long(p[6]) << 16 | long(p[7]) << 24;
}

}  // namespace

ServeBenchResult benchmarkServe(const std::string& scene, int width, int height, double seconds, int inputs, Codec codec) {
  ServeBenchResult r;
  double load[1] = {0};
  if (getloadavg(load, 1) == 1) r.load_before = load[0];
  // the server: any free port, paused, exports into a temporary directory
  const std::filesystem::path out = std::filesystem::temp_directory_path() / ("ambient_bench_serve_" + std::to_string(::getpid()));
  std::filesystem::create_directories(out);
  ServerOptions o;
  o.session.scene = scene;
  o.session.width = width;
  o.session.height = height;
  o.session.playing = false;
  o.session.export_dir = out.string();
  o.config.out_dir = out.string();
  o.config.access = makeAccess("127.0.0.1", "");  // a random token, as a user's server has
  o.config.names = localNames("127.0.0.1", {}, {});
  o.port = 0;
  std::atomic<bool> stop{false};
  std::atomic<int> port{0};
  o.stop = &stop;
  o.on_listening = [&](const std::string& url) { port = std::stoi(url.substr(url.rfind(':') + 1)); };
  std::thread server([&] { runServer(o); });
  while (port == 0) std::this_thread::sleep_for(std::chrono::milliseconds(20));

  asio::io_context io;
  websocket::stream<asio::ip::tcp::socket> ws(io);
  ws.next_layer().connect({asio::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port.load())});
  ws.next_layer().set_option(asio::ip::tcp::no_delay(true));  // as browsers do: input goes out at once
  ws.handshake("127.0.0.1", "/ws?token=" + o.config.access.token);
  const auto say = [&](const std::string& m) {
    ws.text(true);
    ws.write(asio::buffer(m));
  };
  say("r " + std::to_string(width) + " " + std::to_string(height) + " 1");
  say(codec == Codec::H264 ? "c h264" : "c jpeg");
  beast::flat_buffer buffer;
  const auto next = [&] {
    buffer.consume(buffer.size());
    ws.read(buffer);
    return ws.got_binary();
  };
  // the first frames at the size asked for, the run simulated
  std::this_thread::sleep_for(std::chrono::seconds(2));

  // latency: a key that toggles the Help panel (the picture changes), then a ping; the time
  // until a frame answers the ping
  std::vector<double> latency;
  for (uint32_t id = 1; id <= static_cast<uint32_t>(inputs); ++id) {
    const auto t0 = Clock::now();
    say("k H 1");
    say("k H 0");
    say("p " + std::to_string(id));
    for (;;) {
      const bool binary = next();
      if (frameAck(buffer, binary) >= long(id)) break;
      if (!binary && beast::buffers_to_string(buffer.data()).find("\"id\":" + std::to_string(id)) != std::string::npos) break;
    }
    latency.push_back(msSince(t0));
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  std::sort(latency.begin(), latency.end());
  if (!latency.empty()) {
    r.latency_ms_median = latency[latency.size() / 2];
    r.latency_ms_p95 = latency[std::min(latency.size() - 1, latency.size() * 95 / 100)];
  }
  r.latency_samples = static_cast<int>(latency.size());

  // frames a second while playing (the client reads as fast as they come)
  say("k Space 1");
  say("k Space 0");
  for (int i = 0; i < 5; ++i) next();
  int frames = 0;
  double bytes = 0;
  const auto t0 = Clock::now();
  while (msSince(t0) < seconds * 1000) {
    if (next()) {
      ++frames;
      bytes += double(buffer.size());
      r.key_frames += static_cast<const unsigned char*>(buffer.data().data())[12] == 2;
    }
  }
  r.fps = frames / (msSince(t0) / 1000);
  r.kbytes_per_frame = frames ? bytes / frames / 1024 : 0;

  beast::error_code ec;
  ws.close(websocket::close_code::normal, ec);
  stop = true;
  server.join();
  std::error_code fs_ec;
  std::filesystem::remove_all(out, fs_ec);
  return r;
}

}  // namespace ambient::web
