#pragma once
// WsClient: one page's WebSocket. Reads its input messages (text lines, messages.h) within the
// size and rate limits and passes them to the session's inbox (a codec message to the hub);
// writes it frames (binary: a 16-byte header, then a JPEG or an H.264 access unit) and notices
// (text, JSON) one at a time. JPEG frames wait in a single slot, so a client on a slow link
// gets the newest frame when its last write is done, never a queue of stale ones. H.264 frames
// depend on the ones before, so they wait in order in a short chain (frame_chain.h); when it is
// full the chain is dropped, and the client gets nothing until the next IDR (asked for at
// once). A bad message is logged and dropped; a broken connection, a message over
// max_frame_bytes, a client silent past the idle timeout or one that takes no frame for the
// write timeout (a write that does not complete: the client stopped reading) ends this
// client only, and frees its slot.
//
// Frame header (little-endian): uint32 frame number, uint32 the newest ping id of this client
// that the frame answers (0: none), uint16 width, uint16 height (px, the picture: an H.264
// stream's coded size is rounded up to even, the page crops), uint8 kind (0 JPEG, 1 H.264,
// 2 H.264 IDR), three zero bytes.
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include <array>
#include <deque>
#include <memory>
#include <string>

#include "frontend/latest_slot.h"
#include "web/frame_chain.h"
#include "web/hub.h"
#include "web/rate_limit.h"

namespace ambient::web {

class WsClient : public std::enable_shared_from_this<WsClient> {
 public:
  WsClient(boost::asio::ip::tcp::socket socket, Hub& hub);
  // Completes the WebSocket handshake of `request` (an upgrade), then reads and writes.
  void start(boost::beast::http::request<boost::beast::http::string_body> request);
  void sendFrame(std::shared_ptr<const EncodedFrame> frame);
  void sendText(std::string json);
  void close();
  void setId(int id) { id_ = id; }
  void setCodec(Codec codec);
  Codec codec() const { return codec_; }

  static constexpr size_t kHeaderBytes = 16;
  static constexpr size_t kMaxChain = 4;  // H.264 frames waiting for one client

 private:
  void read();
  void onRead(boost::beast::error_code ec, size_t bytes);
  void handle(std::string_view text);
  void refuse(const std::string& why, std::string_view text);
  void pump();
  void writeFrame(std::shared_ptr<const EncodedFrame> frame);
  void onWrite(boost::beast::error_code ec);
  void armWriteDeadline();
  // this client is gone: `why` is logged (empty: an ordinary leave, a tab closed, not logged)
  void end(const std::string& why);

  boost::beast::websocket::stream<boost::beast::tcp_stream> ws_;
  boost::asio::steady_timer write_deadline_;
  boost::beast::flat_buffer buffer_;
  Hub& hub_;
  int id_ = 0;
  Codec codec_ = Codec::Jpeg;
  frontend::LatestSlot<std::shared_ptr<const EncodedFrame>> frame_;   // JPEG
  FrameChain chain_{kMaxChain};                             // H.264
  std::deque<std::string> texts_;
  std::shared_ptr<const EncodedFrame> writing_frame_;
  std::string writing_text_;
  std::array<uint8_t, kHeaderBytes> header_{};
  bool writing_ = false, ended_ = false;
  RateLimit input_, log_budget_;
};

}  // namespace ambient::web
