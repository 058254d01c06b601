#pragma once
// HttpSession: one HTTP connection. Every request must name the server in its Host header
// and, when it says its Origin, come from the server's own page (request_guard.h); it must
// carry the access token (access.h). Else 403. Then it serves:
//   GET /             the page (index.html; loaded with ?token=, it sets the token cookie),
//                     GET /client.js, /keys.js (generated from viewer/keys.h) and
//                     /style.css its files
//   GET /status       the session and the server as JSON (clients, frames, t, edits, widgets)
//   GET /frame.png    the newest frame as the session rendered it (PNG, the test's reference),
//                     encoded off the network thread (frame_png.h)
//   GET /files/NAME   a file of the output directory as a download (downloads.h), NAME
//                     percent-decoded
//   GET /ws           the WebSocket (ws_client.h); 503 when max_clients are connected
// Every response has the security headers (security_headers.h). A request over 8 KiB of
// header or 4 KiB of body, or that is no HTTP, closes the connection; a request must arrive
// within the header timeout (5 s). A connection that waits for a request may be closed to let
// a new one in (connection_table.h).
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>

#include <memory>
#include <optional>
#include <string>

#include "web/access.h"
#include "web/hub.h"
#include "web/request_guard.h"

namespace ambient::web {

struct ServeConfig {
  Access access;
  LocalNames names;     // the Host and Origin headers accepted
  std::string out_dir;  // exports and downloads
  ServeLimits limits;
};

class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  // `id`: the connection's entry in the hub's ConnectionTable
  HttpSession(boost::asio::ip::tcp::socket socket, Hub& hub, const ServeConfig& config, uint64_t id);
  ~HttpSession();
  void start();

 private:
  using Request = boost::beast::http::request<boost::beast::http::string_body>;
  void read();
  void onRead(boost::beast::error_code ec);
  void respond(Request request);
  // why a request is refused (403), or "" when it may be served
  std::string refusal(const Request& request);
  void sendFramePng(bool keep_alive);
  void send(boost::beast::http::status status, std::string content_type, std::string body, bool keep_alive,
            const std::string& cookie = "");
  void sendFile(const std::string& path, const std::string& name, bool keep_alive);
  void afterWrite(bool keep_alive, boost::beast::error_code ec);

  boost::beast::tcp_stream stream_;
  boost::beast::flat_buffer buffer_;
  std::optional<boost::beast::http::request_parser<boost::beast::http::string_body>> parser_;
  Hub& hub_;
  const ServeConfig& config_;
  uint64_t id_;
};

}  // namespace ambient::web
