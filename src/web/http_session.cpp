// The HTTP side: the checks every request passes, then the page, the status, the frame,
// downloads and the WebSocket upgrade.
#include "web/http_session.h"

#include <boost/beast/websocket.hpp>

#include <chrono>

#include "web/downloads.h"
#include "web/log.h"
#include "web/page_assets.h"
#include "web/security_headers.h"
#include "web/url_text.h"
#include "web/ws_client.h"

namespace ambient::web {

namespace beast = boost::beast;
namespace http = beast::http;
namespace asio = boost::asio;

HttpSession::HttpSession(asio::ip::tcp::socket socket, Hub& hub, const ServeConfig& config, uint64_t id)
    : stream_(std::move(socket)), hub_(hub), config_(config), id_(id) {}

HttpSession::~HttpSession() { hub_.connections().remove(id_); }

void HttpSession::start() {
  // made room for a newer connection while waiting for a request: the socket goes
  std::weak_ptr<HttpSession> weak = weak_from_this();
  hub_.connections().setCloser(id_, [weak] {
    if (auto self = weak.lock()) {
      beast::error_code ec;
      self->stream_.socket().close(ec);
    }
  });
  read();
}

void HttpSession::read() {
  parser_.emplace();
  parser_->header_limit(8192);
  parser_->body_limit(4096);
  hub_.connections().setWaiting(id_, true);
  stream_.expires_after(std::chrono::milliseconds(static_cast<long>(config_.limits.header_timeout_s * 1000)));
  http::async_read(stream_, buffer_, *parser_,
                   [self = shared_from_this()](beast::error_code ec, size_t) { self->onRead(ec); });
}

void HttpSession::onRead(beast::error_code ec) {
  hub_.connections().setWaiting(id_, false);
  if (ec == http::error::end_of_stream || ec == beast::error::timeout || ec == asio::error::operation_aborted) {
    stream_.socket().shutdown(asio::ip::tcp::socket::shutdown_send, ec);
    return;
  }
  if (ec) {
    // not HTTP, or over the limits: the connection goes, the server stays
    if (hub_.mayLogRefusal()) logLine("dropped a connection: " + ec.message());
    stream_.socket().close(ec);
    return;
  }
  respond(parser_->release());
}

namespace {

std::string_view view(boost::beast::string_view v) { return {v.data(), v.size()}; }

}  // namespace

std::string HttpSession::refusal(const Request& req) {
  const std::string_view host = view(req[http::field::host]), origin = view(req[http::field::origin]);
  HubCounters& k = hub_.counters();
  if (!hostAllowed(config_.names, host)) return ++k.host_refused, "Host '" + printable(host) + "' is not this server (--allow-host names others)";
  if (!originAllowed(config_.names, origin, host))
    return ++k.origin_refused, "a page of another origin, '" + printable(origin) + "' (--allow-origin names others)";
  if (!allowed(config_.access, Credentials{view(req.target()), view(req[http::field::cookie]), view(req[http::field::authorization])}))
    return ++k.token_refused, "no or wrong access token (open the URL ambient serve printed: it holds ?token=...)";
  return "";
}

void HttpSession::respond(Request req) {
  ++hub_.counters().http_requests;
  const bool keep = req.keep_alive();
  const std::string target(req.target());
  const std::string_view path = targetPath(target);
  if (const std::string why = refusal(req); !why.empty()) {
    ++hub_.counters().http_refused;
    if (hub_.mayLogRefusal()) logLine("refused " + printable(path) + ": " + why);
    return send(http::status::forbidden, "text/plain", "403 forbidden: " + why + "\n", false);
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
  // the page; loaded with the token in its URL, it gets the token as a cookie (the page then
  // drops it from the address bar, and its socket and downloads carry the cookie)
  const std::string asset = path == "/" || path == "/index.html" ? "index.html" : std::string(path.substr(1));
  if (const auto a = pageAsset(asset)) {
    const bool by_url = !config_.access.token.empty() && allowed(config_.access, target);
    return send(http::status::ok, std::string(a->content_type), std::string(a->body), keep,
                by_url && asset == "index.html" ? tokenCookie(config_.access) : "");
  }
  // browsers ask for an icon with every page load; there is none, and that is no error
  if (path == "/favicon.ico") return send(http::status::no_content, "text/plain", "", keep);
  if (path == "/status") return send(http::status::ok, "application/json", hub_.statusJson(), keep);
  if (path == "/frame.png") return sendFramePng(keep);
  if (path.rfind("/files/", 0) == 0) {
    const std::optional<std::string> name = percentDecode(path.substr(7));
    const std::string file = name ? exportFilePath(config_.out_dir, *name) : "";
    if (!file.empty()) return sendFile(file, *name, keep);
  }
  send(http::status::not_found, "text/plain", "404 not found\n", keep);
}

void HttpSession::sendFramePng(bool keep) {
  const auto image = hub_.lastImage();
  if (!image) return send(http::status::service_unavailable, "text/plain", "no frame yet\n", keep);
  // encoded on FramePng's thread; the answer goes out on the network thread, which keeps
  // running until it has (the work guard: a shutdown awaits it)
  auto work = asio::make_work_guard(stream_.get_executor());
  hub_.framePng().encode(image, [self = shared_from_this(), keep, work](std::shared_ptr<const std::string> png) {
    asio::post(self->stream_.get_executor(), [self, keep, png] { self->send(http::status::ok, "image/png", *png, keep); });
  });
}

void HttpSession::send(http::status status, std::string type, std::string body, bool keep, const std::string& cookie) {
  auto res = std::make_shared<http::response<http::string_body>>(status, 11);
  addSecurityHeaders(*res);
  res->set(http::field::content_type, type);
  if (!cookie.empty()) res->set(http::field::set_cookie, cookie);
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
  addSecurityHeaders(*res);
  res->set(http::field::content_type, contentType(name));
  res->set(http::field::content_disposition, contentDisposition(name));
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
