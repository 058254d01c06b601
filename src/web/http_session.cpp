// The HTTP side: the page, the status, the frame, downloads and the WebSocket upgrade.
#include "web/http_session.h"

#include <boost/beast/websocket.hpp>

#include <chrono>

#include "image/png.h"
#include "web/downloads.h"
#include "web/log.h"
#include "web/page_assets.h"
#include "web/ws_client.h"

namespace ambient::web {

namespace beast = boost::beast;
namespace http = beast::http;
namespace asio = boost::asio;

HttpSession::HttpSession(asio::ip::tcp::socket socket, Hub& hub, const ServeConfig& config)
    : stream_(std::move(socket)), hub_(hub), config_(config) {
  ++hub_.httpConnections();
}

HttpSession::~HttpSession() { --hub_.httpConnections(); }

void HttpSession::read() {
  parser_.emplace();
  parser_->header_limit(8192);
  parser_->body_limit(4096);
  stream_.expires_after(std::chrono::seconds(15));
  http::async_read(stream_, buffer_, *parser_,
                   [self = shared_from_this()](beast::error_code ec, size_t) { self->onRead(ec); });
}

void HttpSession::onRead(beast::error_code ec) {
  if (ec == http::error::end_of_stream || ec == beast::error::timeout) {
    stream_.socket().shutdown(asio::ip::tcp::socket::shutdown_send, ec);
    return;
  }
  if (ec) {
    // not HTTP, or over the limits: the connection goes, the server stays
    logLine("dropped a connection: " + ec.message());
    stream_.socket().close(ec);
    return;
  }
  respond(parser_->release());
}

void HttpSession::respond(Request req) {
  ++hub_.counters().http_requests;
  const bool keep = req.keep_alive();
  const std::string target(req.target());
  const std::string_view path = targetPath(target);
  if (!allowed(config_.access, target)) {
    ++hub_.counters().http_refused;
    logLine("refused " + std::string(path.substr(0, 64)) + ": no or wrong access token");
    return send(http::status::forbidden, "text/plain", "403 forbidden: this server needs its access token (?token=...)\n", false);
  }
  if (req.method() != http::verb::get) return send(http::status::method_not_allowed, "text/plain", "GET only\n", false);

  if (path == "/ws") {
    if (!beast::websocket::is_upgrade(req)) return send(http::status::bad_request, "text/plain", "WebSocket only\n", false);
    if (hub_.clients() >= hub_.limits().max_clients) {
      ++hub_.counters().clients_refused;
      return send(http::status::service_unavailable, "text/plain", "too many clients\n", false);
    }
    stream_.expires_never();
    std::make_shared<WsClient>(stream_.release_socket(), hub_)->start(std::move(req));
    return;
  }
  if (path == "/" || path == "/index.html" || path == "/client.js") {
    const auto a = pageAsset(path == "/client.js" ? "client.js" : "index.html");
    if (a) return send(http::status::ok, std::string(a->content_type), std::string(a->body), keep);
  }
  if (path == "/status") return send(http::status::ok, "application/json", hub_.statusJson(), keep);
  if (path == "/frame.png") {
    const auto image = hub_.lastImage();
    if (!image) return send(http::status::service_unavailable, "text/plain", "no frame yet\n", keep);
    const std::vector<uint8_t> png = image::encodePng(*image);
    return send(http::status::ok, "image/png", std::string(png.begin(), png.end()), keep);
  }
  if (path.rfind("/files/", 0) == 0) {
    const std::string name(path.substr(7));
    const std::string file = exportFilePath(config_.out_dir, name);
    if (!file.empty()) return sendFile(file, name, keep);
  }
  send(http::status::not_found, "text/plain", "404 not found\n", keep);
}

void HttpSession::send(http::status status, std::string type, std::string body, bool keep) {
  auto res = std::make_shared<http::response<http::string_body>>(status, 11);
  res->set(http::field::server, "ambient");
  res->set(http::field::content_type, type);
  res->set(http::field::cache_control, "no-store");
  res->keep_alive(keep);
  res->body() = std::move(body);
  res->prepare_payload();
  http::async_write(stream_, *res, [self = shared_from_this(), res, keep](beast::error_code ec, size_t) { self->afterWrite(keep, ec); });
}

void HttpSession::sendFile(const std::string& path, const std::string& name, bool keep) {
  beast::error_code ec;
  http::file_body::value_type body;
  body.open(path.c_str(), beast::file_mode::scan, ec);
  if (ec) return send(http::status::not_found, "text/plain", "404 not found\n", keep);
  auto res = std::make_shared<http::response<http::file_body>>(std::piecewise_construct, std::make_tuple(std::move(body)),
                                                               std::make_tuple(http::status::ok, 11));
  res->set(http::field::server, "ambient");
  res->set(http::field::content_type, contentType(name));
  res->set(http::field::content_disposition, "attachment; filename=\"" + name + "\"");
  res->keep_alive(keep);
  res->prepare_payload();
  stream_.expires_after(std::chrono::minutes(10));
  http::async_write(stream_, *res, [self = shared_from_this(), res, keep](beast::error_code ec, size_t) { self->afterWrite(keep, ec); });
}

void HttpSession::afterWrite(bool keep, beast::error_code ec) {
  if (ec) return;
  if (!keep) {
    stream_.socket().shutdown(asio::ip::tcp::socket::shutdown_send, ec);
    return;
  }
  read();
}

}  // namespace ambient::web
