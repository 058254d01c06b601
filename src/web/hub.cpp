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
  for (const auto& [id, ping] : acks) text(id, "{\"type\":\"ack\",\"id\":" + std::to_string(ping) + "}");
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
  std::string j = "{";
  j += "\"clients\":" + std::to_string(clients()) + ",\"clients_joined\":" + std::to_string(k.clients_joined) +
       ",\"clients_refused\":" + std::to_string(k.clients_refused) + ",\"h264_clients\":" + std::to_string(h264Clients()) +
       ",\"key_requests\":" + std::to_string(k.key_requests);
  j += ",\"frames_sent\":" + std::to_string(k.frames_sent) + ",\"frames_skipped\":" + std::to_string(k.frames_skipped) +
       ",\"frames_rendered\":" + std::to_string(s.frames_rendered) +
       ",\"last_frame\":" + std::to_string(last_ ? last_->number : 0);
  j += ",\"messages\":" + std::to_string(k.messages) + ",\"refused\":" + std::to_string(k.refused) +
       ",\"rate_dropped\":" + std::to_string(k.rate_dropped) + ",\"inbox_dropped\":" + std::to_string(k.inbox_dropped) +
       ",\"events_applied\":" + std::to_string(s.events_applied);
  j += ",\"http_requests\":" + std::to_string(k.http_requests) + ",\"http_refused\":" + std::to_string(k.http_refused) +
       ",\"host_refused\":" + std::to_string(k.host_refused) + ",\"origin_refused\":" + std::to_string(k.origin_refused) +
       ",\"token_refused\":" + std::to_string(k.token_refused) + ",\"clients_timed_out\":" + std::to_string(k.clients_timed_out) +
       ",\"connections\":" + std::to_string(connections_.size()) +
       ",\"connections_evicted\":" + std::to_string(connections_.evicted()) +
       ",\"connections_refused\":" + std::to_string(connections_.refused());
  j += ",\"t\":" + jsonNumber(s.t) + ",\"playing\":" + (s.playing ? "true" : "false") +
       ",\"complete\":" + (s.complete ? "true" : "false") +
       ",\"generation\":" + std::to_string(s.generation) + ",\"width\":" + std::to_string(s.width) +
       ",\"height\":" + std::to_string(s.height) + ",\"ui_scale\":" + jsonNumber(s.ui_scale) +
       ",\"message\":" + jsonString(s.message);
  j += ",\"edits\":{";
  bool first = true;
  for (const auto& [key, value] : s.edits) {
    j += (first ? "" : ",") + jsonString(key) + ":" + jsonString(value);
    first = false;
  }
  j += "},\"widgets\":{";
  first = true;
  for (const auto& [key, r] : s.widgets) {
    j += (first ? "" : ",") + jsonString(key) + ":[" + jsonNumber(r[0]) + "," + jsonNumber(r[1]) + "," +
         jsonNumber(r[2]) + "," + jsonNumber(r[3]) + "]";
    first = false;
  }
  return j + "}}";
}

}  // namespace ambient::web
