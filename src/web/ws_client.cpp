// One page's WebSocket: limits on what comes in, one write at a time going out.
#include "web/ws_client.h"

#include <chrono>

#include "web/json.h"
#include "web/log.h"
#include "web/security_headers.h"

namespace ambient::web {

namespace beast = boost::beast;
namespace websocket = beast::websocket;
namespace asio = boost::asio;

namespace {
constexpr size_t kMaxTexts = 32;  // notices waiting for one client; the oldest go first
}

WsClient::WsClient(asio::ip::tcp::socket socket, Hub& hub)
    : ws_(std::move(socket)), write_deadline_(ws_.get_executor()), hub_(hub), input_(hub.limits().events_per_second, hub.limits().event_burst),
      log_budget_(2, 10) {}

void WsClient::start(beast::http::request<beast::http::string_body> request) {
  // timeouts: the handshake, and pings when idle so a vanished client is noticed
  websocket::stream_base::timeout t{};
  t.handshake_timeout = std::chrono::seconds(10);
  t.idle_timeout = std::chrono::milliseconds(static_cast<long>(hub_.limits().idle_timeout_s * 1000));
  t.keep_alive_pings = true;
  beast::get_lowest_layer(ws_).expires_never();
  ws_.set_option(t);
  ws_.read_message_max(hub_.limits().max_frame_bytes);
  ws_.set_option(websocket::stream_base::decorator([](websocket::response_type& res) { addSecurityHeaders(res); }));
  ws_.async_accept(request, [self = shared_from_this()](beast::error_code ec) {
    if (ec) return self->end("handshake failed: " + ec.message());
    if (self->hub_.join(self) == 0) {
      logLine("refused a client: " + std::to_string(self->hub_.limits().max_clients) + " are connected");
      self->ended_ = true;
      self->ws_.async_close(websocket::close_reason(websocket::close_code::try_again_later, "too many clients"),
                            [self](beast::error_code) {});
      return;
    }
    self->sendText(
        JsonWriter().begin().field("type", "hello").field("client", self->id_).field("session", self->hub_.sessionId()).end().str());
    self->read();
  });
}

void WsClient::read() {
  ws_.async_read(buffer_, [self = shared_from_this()](beast::error_code ec, size_t n) { self->onRead(ec, n); });
}

void WsClient::onRead(beast::error_code ec, size_t) {
  if (ec == websocket::error::message_too_big)
    return end("sent a message over " + std::to_string(hub_.limits().max_frame_bytes) + " bytes; closed");
  // a tab closed or reloaded ends its connection one of these ways: a leave, not an error
  if (ec == websocket::error::closed || ec == asio::error::eof || ec == asio::error::connection_reset ||
      ec == asio::error::broken_pipe || ec == asio::error::not_connected)
    return end("");
  if (ec) return end(ec.message());
  const bool text = ws_.got_text();
  const std::string message = beast::buffers_to_string(buffer_.data());
  buffer_.consume(buffer_.size());
  if (!text) refuse("binary message", "");
  else handle(message);
  read();
}

void WsClient::handle(std::string_view text) {
  HubCounters& k = hub_.counters();
  ++k.messages;
  if (!input_.allow()) {
    ++k.rate_dropped;
    if (log_budget_.allow()) logLine("client " + std::to_string(id_) + ": over the input rate; events dropped");
    return;
  }
  Message m = parseMessage(text);
  if (const auto* r = std::get_if<Refused>(&m)) return refuse(r->reason, text);
  if (const auto* c = std::get_if<CodecMessage>(&m)) return hub_.setCodec(id_, c->codec);
  // an edit is logged by the session only within this client's log budget
  const bool log = !std::holds_alternative<EditMessage>(m) || log_budget_.allow();
  if (!hub_.state().inbox.push(Inbound{id_, std::move(m), log})) ++k.inbox_dropped;
}

void WsClient::refuse(const std::string& why, std::string_view text) {
  ++hub_.counters().refused;
  if (!log_budget_.allow()) return;  // a flood of bad messages is not a flood of log lines
  logLine("client " + std::to_string(id_) + ": dropped a message (" + why + ")" +
          (text.empty() ? "" : ": \"" + printable(text, 40) + "\""));
}

void WsClient::setCodec(Codec codec) {
  if (codec == codec_) return;
  codec_ = codec;
  frame_.take();
  chain_.reset();
}

void WsClient::sendFrame(std::shared_ptr<const EncodedFrame> frame) {
  if (ended_) return;
  HubCounters& k = hub_.counters();
  if (codec_ == Codec::H264) {
    if (!frame->h264) return;  // encoded before this client changed codec
    const FrameChain::Put r = chain_.put(std::move(frame));
    k.frames_skipped += r.dropped;
    if (r.want_key) hub_.requestKey();
  } else {
    if (!frame->jpeg) return;  // encoded before this client joined or changed codec
    if (frame_.put(std::move(frame))) ++k.frames_skipped;
  }
  pump();
}

void WsClient::sendText(std::string json) {
  if (ended_) return;
  if (texts_.size() >= kMaxTexts) texts_.pop_front();
  texts_.push_back(std::move(json));
  pump();
}

void WsClient::pump() {
  // one write at a time (Beast's rule); notices before frames (they are small)
  if (writing_ || ended_) return;
  if (!texts_.empty()) {
    writing_text_ = std::move(texts_.front());
    texts_.pop_front();
    writing_ = true;
    armWriteDeadline();
    ws_.text(true);
    ws_.async_write(asio::buffer(writing_text_), [self = shared_from_this()](beast::error_code ec, size_t) { self->onWrite(ec); });
    return;
  }
  if (codec_ == Codec::H264) {
    if (auto next = chain_.take()) writeFrame(std::move(next));
    return;
  }
  if (auto next = frame_.take()) writeFrame(std::move(*next));
}

// the header, then the payload of this client's codec
void WsClient::writeFrame(std::shared_ptr<const EncodedFrame> frame) {
  writing_frame_ = std::move(frame);
  const EncodedFrame& f = *writing_frame_;
  const bool h264 = codec_ == Codec::H264;
  const auto ack = f.acks.find(id_);
  const uint32_t ping = ack == f.acks.end() ? 0 : ack->second;
  const uint32_t words[2] = {f.number, ping};
  header_.fill(0);
  for (int i = 0; i < 8; ++i) header_[i] = static_cast<uint8_t>(words[i / 4] >> (8 * (i % 4)));
  const int w = f.image ? f.image->width : 0, h = f.image ? f.image->height : 0;
  header_[8] = uint8_t(w), header_[9] = uint8_t(w >> 8), header_[10] = uint8_t(h), header_[11] = uint8_t(h >> 8);
  header_[12] = h264 ? (f.key ? 2 : 1) : 0;
  writing_ = true;
  armWriteDeadline();
  ws_.binary(true);
  const std::array<asio::const_buffer, 2> buffers{asio::buffer(header_), asio::buffer(h264 ? *f.h264 : *f.jpeg)};
  ws_.async_write(buffers, [self = shared_from_this()](beast::error_code ec, size_t) {
    if (!ec) ++self->hub_.counters().frames_sent;
    self->onWrite(ec);
  });
}

// a write that has not completed after write_timeout_s: the client stopped reading, and
// holds a slot it does not use; its socket is closed (which ends the write with an error)
void WsClient::armWriteDeadline() {
  write_deadline_.expires_after(std::chrono::milliseconds(static_cast<long>(hub_.limits().write_timeout_s * 1000)));
  write_deadline_.async_wait([self = shared_from_this()](beast::error_code ec) {
    if (ec || !self->writing_ || self->ended_) return;
    ++self->hub_.counters().clients_timed_out;
    self->end("took no frame for " + std::to_string(static_cast<int>(self->hub_.limits().write_timeout_s)) + " s; closed");
    beast::get_lowest_layer(self->ws_).socket().close(ec);
  });
}

void WsClient::onWrite(beast::error_code ec) {
  write_deadline_.cancel();
  writing_ = false;
  writing_frame_.reset();
  if (ec == asio::error::connection_reset || ec == asio::error::broken_pipe || ec == asio::error::not_connected) return end("");
  if (ec) return end("write failed: " + ec.message());
  pump();
}

void WsClient::close() {
  if (ended_) return;
  ended_ = true;
  ws_.async_close(websocket::close_code::going_away, [self = shared_from_this()](beast::error_code) {});
}

void WsClient::end(const std::string& why) {
  if (id_ != 0 && !ended_ && !why.empty()) logLine("client " + std::to_string(id_) + ": " + why);
  ended_ = true;
  if (id_ != 0) hub_.leave(id_);
  id_ = 0;
}

}  // namespace ambient::web
