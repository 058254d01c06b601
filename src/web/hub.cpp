// The clients and what goes to them.
#include "web/hub.h"

#include "web/access.h"
#include "web/json.h"
#include "web/log.h"
#include "web/ws_client.h"

namespace ambient::web {

Hub::Hub(SharedState& state, const ServeLimits& limits)
    : state_(state), limits_(limits), session_id_(randomToken().substr(0, 16)),
      connections_(limits.max_connections, limits.max_per_address) {}

int Hub::join(const std::shared_ptr<WsClient>& client) {
  if (clients() >= limits_.max_clients) {
    ++counters_.clients_refused;
    return 0;
  }
  const int id = next_id_++;
  clients_[id] = client;
  client->setId(id);
  ++counters_.clients_joined;
  state_.clients = clients();
  countCodecs();
  state_.render_now = true;
  // the newest frame at once; a fresh one follows
  if (last_ && last_->jpeg) client->sendFrame(last_);
  logLine("client " + std::to_string(id) + " connected (" + std::to_string(clients()) + " now)");
  return id;
}

void Hub::leave(int id) {
  if (clients_.erase(id) == 0) return;
  state_.clients = clients();
  countCodecs();
  logLine("client " + std::to_string(id) + " left (" + std::to_string(clients()) + " now)");
}

void Hub::setCodec(int id, Codec codec) {
  const auto it = clients_.find(id);
  if (it == clients_.end()) return;
  it->second->setCodec(codec);
  countCodecs();
  logLine("client " + std::to_string(id) + ": frames as " + (codec == Codec::H264 ? "H.264" : "JPEG"));
  if (codec == Codec::H264) state_.want_idr = true;
  state_.render_now = true;
}

void Hub::requestKey() {
  ++counters_.key_requests;
  state_.want_idr = true;
  state_.render_now = true;
}

void Hub::countCodecs() {
  int h264 = 0;
  for (const auto& [id, c] : clients_) h264 += c->codec() == Codec::H264;
  state_.h264_clients = h264;
  state_.jpeg_clients = clients() - h264;
}

void Hub::closeAll() {
  auto all = clients_;
  for (auto& [id, c] : all) c->close();
  clients_.clear();
  state_.clients = 0;
  countCodecs();
}

void Hub::frame(EncodedFrame f) {
  last_ = std::make_shared<const EncodedFrame>(std::move(f));
  for (auto& [id, c] : clients_) c->sendFrame(last_);
}

void Hub::acks(const std::map<int, uint32_t>& acks) {
  for (const auto& [id, ping] : acks) text(id, JsonWriter().begin().field("type", "ack").field("id", ping).end().str());
}

void Hub::text(int id, const std::string& json) {
  const auto it = clients_.find(id);
  if (it != clients_.end()) it->second->sendText(json);
}

void Hub::textAll(const std::string& json) {
  for (auto& [id, c] : clients_) c->sendText(json);
}

std::string Hub::statusJson() {
  SessionStatus s;
  {
    std::lock_guard lock(state_.status_mutex);
    s = state_.status;
  }
  const HubCounters& k = counters_;
  JsonWriter j;
  // the clients, the frames and the messages
  j.begin().field("clients", clients()).field("clients_joined", k.clients_joined).field("clients_refused", k.clients_refused);
  j.field("h264_clients", h264Clients()).field("key_requests", k.key_requests);
  j.field("frames_sent", k.frames_sent).field("frames_skipped", k.frames_skipped).field("frames_rendered", s.frames_rendered);
  j.field("last_frame", last_ ? last_->number : 0u);
  j.field("messages", k.messages).field("refused", k.refused).field("rate_dropped", k.rate_dropped);
  j.field("inbox_dropped", k.inbox_dropped).field("events_applied", s.events_applied);
  // HTTP and the connections
  j.field("http_requests", k.http_requests).field("http_refused", k.http_refused).field("host_refused", k.host_refused);
  j.field("origin_refused", k.origin_refused).field("token_refused", k.token_refused);
  j.field("clients_timed_out", k.clients_timed_out).field("connections", connections_.size());
  j.field("connections_evicted", connections_.evicted()).field("connections_refused", connections_.refused());
  // the session
  j.field("t", s.t).field("playing", s.playing).field("complete", s.complete).field("generation", s.generation);
  j.field("width", s.width).field("height", s.height).field("ui_scale", double(s.ui_scale)).field("message", s.message);
  j.key("edits").begin();
  for (const auto& [key, value] : s.edits) j.field(key, value);
  j.end().key("widgets").begin();
  for (const auto& [key, r] : s.widgets) {
    j.key(key).beginArray();
    for (const float v : r) j.value(double(v));
    j.endArray();
  }
  return j.end().end().str();
}

}  // namespace ambient::web
