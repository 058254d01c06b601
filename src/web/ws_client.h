#pragma once
// WsClient: one page's WebSocket. Reads its input messages (text lines, messages.h) within the
// size and rate limits and passes them to the session's inbox; writes it frames (binary: a
// 12-byte header, then the JPEG) and notices (text, JSON) one at a time. Frames wait in a
// single slot, so a client on a slow link gets the newest frame when its last write is done,
// never a queue of stale ones. A bad message is logged and dropped; a broken connection, a
// message over max_frame_bytes or a client silent past the idle timeout ends this client only.
//
// Frame header (little-endian): uint32 frame number, uint32 the newest ping id of this client
// that the frame answers (0: none), uint16 width, uint16 height (px).
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include <array>
#include <deque>
#include <memory>
#include <string>

#include "web/hub.h"
#include "web/latest_slot.h"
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

 private:
  void read();
  void onRead(boost::beast::error_code ec, size_t bytes);
  void handle(std::string_view text);
  void refuse(const std::string& why, std::string_view text);
  void pump();
  void onWrite(boost::beast::error_code ec);
  void end(const std::string& why);

  boost::beast::websocket::stream<boost::beast::tcp_stream> ws_;
  boost::beast::flat_buffer buffer_;
  Hub& hub_;
  int id_ = 0;
  LatestSlot<std::shared_ptr<const EncodedFrame>> frame_;
  std::deque<std::string> texts_;
  std::shared_ptr<const EncodedFrame> writing_frame_;
  std::string writing_text_;
  std::array<uint8_t, 12> header_{};
  bool writing_ = false, ended_ = false;
  RateLimit input_, log_budget_;
};

}  // namespace ambient::web
