#pragma once
// HttpSession: one HTTP connection. Serves, each only with the access token when one is set
// (access.h; 403 without it):
//   GET /             the page (index.html), GET /client.js its script
//   GET /status       the session and the server as JSON (clients, frames, t, edits, widgets)
//   GET /frame.png    the newest frame as the session rendered it (PNG, the test's reference)
//   GET /files/NAME   a file of the output directory as a download (downloads.h)
//   GET /ws           the WebSocket (ws_client.h); 503 when max_clients are connected
// A request over 8 KiB of header or 4 KiB of body, or that is no HTTP, closes the connection;
// each read has a 15 s deadline.
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>

#include <memory>
#include <optional>
#include <string>

#include "web/access.h"
#include "web/hub.h"

namespace ambient::web {

struct ServeConfig {
  Access access;
  std::string out_dir;  // exports and downloads
  ServeLimits limits;
};

class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(boost::asio::ip::tcp::socket socket, Hub& hub, const ServeConfig& config);
  ~HttpSession();
  void start() { read(); }

 private:
  using Request = boost::beast::http::request<boost::beast::http::string_body>;
  void read();
  void onRead(boost::beast::error_code ec);
  void respond(Request request);
  void send(boost::beast::http::status status, std::string content_type, std::string body, bool keep_alive);
  void sendFile(const std::string& path, const std::string& name, bool keep_alive);
  void afterWrite(bool keep_alive, boost::beast::error_code ec);

  boost::beast::tcp_stream stream_;
  boost::beast::flat_buffer buffer_;
  std::optional<boost::beast::http::request_parser<boost::beast::http::string_body>> parser_;
  Hub& hub_;
  const ServeConfig& config_;
};

}  // namespace ambient::web
