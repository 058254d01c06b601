#pragma once
// What the session thread and the network thread share: the inbox of the clients' messages,
// the frames between the renderer and the encoder (newest wins), the session's status for
// /status, and the number of clients. Everything else crosses by posting to the network's
// io_context.
#include <array>
#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "frontend/inbox.h"
#include "frontend/latest_slot.h"
#include "image/image.h"
#include "web/messages.h"

namespace ambient::web {

// a client's message for the session (never a Refused one)
struct Inbound {
  int client = 0;
  Message message;
  bool log = true;  // within its client's log budget: the session may log it (an edit)
};

// a rendered frame on its way to the encoder: the picture and, per client, the newest ping
// that the picture answers
struct RawFrame {
  std::shared_ptr<const image::Image> image;
  std::map<int, uint32_t> acks;
  uint32_t number = 0;
};

// the session as /status shows it (written by the session thread)
struct SessionStatus {
  double t = 0;                // s, the playhead
  bool playing = false;
  bool complete = false;       // the current run reached t_end
  long generation = 0;         // runs started (an edit of the simulation starts one)
  int width = 0, height = 0;   // px of the frames
  float ui_scale = 1;
  long frames_rendered = 0;
  long events_applied = 0;
  std::string message;         // the last export's result
  std::map<std::string, std::string> edits;                 // key -> TOML value
  std::map<std::string, std::array<float, 4>> widgets;     // key -> x, y, w, h px
};

struct SharedState {
  // bounded: a full inbox drops the newest message (the limit is far above what the rate
  // limits let in; it guards against a stalled session thread)
  frontend::Inbox<Inbound> inbox;
  frontend::LatestSlot<RawFrame> to_encoder;
  std::atomic<int> clients{0};
  std::atomic<bool> render_now{false};  // a client joined or changed codec: send a fresh frame
  std::atomic<int> jpeg_clients{0}, h264_clients{0};  // the encoder makes what someone wants
  std::atomic<bool> want_idr{false};  // an H.264 client joined or lost a frame: the next is an IDR
  std::atomic<bool> stop{false};
  std::mutex status_mutex;
  SessionStatus status;
};

}  // namespace ambient::web
