#pragma once
// Hub: the connected clients, on the network thread. It hands every client the newest frame
// (a JPEG client has one pending slot: latest wins; an H.264 client a short chain, ws_client.h),
// routes notices to one client or all, keeps the last frame for a client that joins and for
// /frame.png, counts the clients of each codec for the encoder, and what /status shows.
// Only the network thread calls it (the session and encoder threads post to it).
#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "image/image.h"
#include "web/connection_table.h"
#include "web/frame_png.h"
#include "web/rate_limit.h"
#include "web/shared_state.h"

namespace ambient::web {

class WsClient;

// one picture as each codec some client wants it (null: no client wanted it)
struct EncodedFrame {
  std::shared_ptr<const std::string> jpeg;
  std::shared_ptr<const std::string> h264;    // one access unit, Annex B
  bool key = false;                           // h264 is an IDR
  std::shared_ptr<const image::Image> image;  // the picture, for /frame.png
  std::map<int, uint32_t> acks;               // client -> the newest ping this frame answers
  uint32_t number = 0;
};

struct ServeLimits {
  int max_clients = 8;               // WebSocket clients at once; the next gets 503
  int max_connections = 64;          // HTTP connections at once (page, status, downloads) ...
  int max_per_address = 32;          // ... and from one client address (connection_table.h)
  double header_timeout_s = 5;       // to send a request's header and body
  double write_timeout_s = 10;       // a client that takes no frame for this long is closed
  double events_per_second = 250;    // input messages per client, on average ...
  double event_burst = 500;          // ... with bursts of this many; the excess is dropped
  size_t max_frame_bytes = 65536;    // a WebSocket message over this closes the connection
                                     // (one over kMaxMessageBytes is only dropped)
  double idle_timeout_s = 20;        // a client that answers no ping for this long is gone
};

struct HubCounters {
  long frames_sent = 0, frames_skipped = 0;  // skipped: replaced in a slot before it was sent
  long messages = 0, refused = 0, rate_dropped = 0, inbox_dropped = 0;
  long clients_joined = 0, clients_refused = 0, http_requests = 0, http_refused = 0;
  long host_refused = 0, origin_refused = 0, token_refused = 0;  // why (http_refused: all three)
  long clients_timed_out = 0;  // took no frame for write_timeout_s
  long key_requests = 0;  // IDRs asked for because an H.264 client lost a frame
};

class Hub {
 public:
  Hub(SharedState& state, const ServeLimits& limits);

  // Registers a client; its id, or 0 when max_clients are connected.
  int join(const std::shared_ptr<WsClient>& client);
  void leave(int id);
  // A client's codec (every client starts with JPEG); H.264 asks for an IDR.
  void setCodec(int id, Codec codec);
  // An H.264 client lost a frame: the next frame is an IDR, and there is a next frame.
  void requestKey();
  void closeAll();

  void frame(EncodedFrame frame);
  void acks(const std::map<int, uint32_t>& acks);
  void text(int id, const std::string& json);
  void textAll(const std::string& json);

  std::string statusJson();
  std::shared_ptr<const image::Image> lastImage() const { return last_ ? last_->image : nullptr; }
  int clients() const { return static_cast<int>(clients_.size()); }
  // this server's run, random: a page that reconnects to a restarted server can tell
  const std::string& sessionId() const { return session_id_; }
  int h264Clients() const { return state_.h264_clients; }

  SharedState& state() { return state_; }
  const ServeLimits& limits() const { return limits_; }
  HubCounters& counters() { return counters_; }
  ConnectionTable& connections() { return connections_; }
  FramePng& framePng() { return frame_png_; }
  // log lines about refused requests: a few a second, so a flood is not a flood of lines
  bool mayLogRefusal() { return refusal_log_.allow(); }

 private:
  void countCodecs();

  SharedState& state_;
  ServeLimits limits_;
  std::string session_id_;
  std::map<int, std::shared_ptr<WsClient>> clients_;
  std::shared_ptr<const EncodedFrame> last_;
  int next_id_ = 1;
  ConnectionTable connections_;
  FramePng frame_png_;
  RateLimit refusal_log_{5, 20};
  HubCounters counters_;
};

}  // namespace ambient::web
