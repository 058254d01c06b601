// The session thread (its loop is frontend/session_loop.h's) and the encoder thread.
#include "web/session_loop.h"

#include <chrono>
#include <cstring>
#include <exception>
#include <set>

#include "frontend/session_loop.h"
#include "output/h264_stream.h"
#include "web/downloads.h"
#include "web/jpeg.h"
#include "web/json.h"
#include "web/log.h"

namespace ambient::web {
namespace {

using frontend::Clock;

std::string filesJson(const std::vector<ExportFile>& files) {
  JsonWriter j;
  j.begin().field("type", "files").key("files").beginArray();
  for (const ExportFile& f : files) j.begin().field("name", f.name).field("bytes", f.bytes).field("mtime", f.mtime_ns).end();
  return j.endArray().end().str();
}

bool samePicture(const image::Image& a, const image::Image& b) {
  return a.width == b.width && a.height == b.height && std::memcmp(a.rgba.data(), b.rgba.data(), a.rgba.size()) == 0;
}

// what the session thread keeps between iterations
struct LoopState {
  std::map<int, uint32_t> acks;  // per client, the newest ping applied (every frame carries them,
                                 // so a frame the encoder dropped loses no answer)
  std::map<int, uint32_t> unanswered;  // pings since the last frame
  std::shared_ptr<const image::Image> last;
  std::vector<ExportFile> files;
  std::set<std::string> skipped_logged;  // names of files left out of the list, logged once
  uint32_t frame_number = 0;
  long frames = 0, events = 0;
};

// a file of the output directory that is not offered for its name: one log line (of the
// first 100 such names)
void logSkipped(const std::vector<std::string>& names, std::set<std::string>& logged) {
  for (const std::string& n : names) {
    if (logged.size() >= 100 || !logged.insert(n).second) continue;
    logLine("not offered for download (its name is not plain UTF-8): \"" + printable(n, 80) + "\"");
  }
}

// one client message, applied to the session
void apply(viewer::Session& session, const Inbound& in, LoopState& ls, const Post& post) {
  if (const auto* e = std::get_if<viewer::InputEvent>(&in.message)) {
    session.handle(*e);
    ++ls.events;
  } else if (const auto* edit = std::get_if<EditMessage>(&in.message)) {
    const auto refused = session.edit(edit->key, edit->value);
    if (in.log)
      logLine("client " + std::to_string(in.client) + ": edit " + printable(edit->key) + " = " + printable(edit->value) +
              (refused ? " refused: " + printable(*refused, 160) : ""));
    JsonWriter j;
    j.begin().field("type", "edit").field("key", edit->key).field("ok", !refused);
    if (refused) j.field("error", *refused);
    const std::string json = j.end().str();
    post([client = in.client, json](Hub& hub) { hub.text(client, json); });
    ++ls.events;
  } else if (const auto* p = std::get_if<PingMessage>(&in.message)) {
    ls.acks[in.client] = p->id;
    ls.unanswered[in.client] = p->id;
    if (ls.acks.size() > 64) ls.acks.erase(ls.acks.begin());  // the oldest clients
  }
}

// a message whose handling throws is dropped with a log line: no client's message ends the
// session (Session::edit already turns an edit's errors into refusals; this is the net below)
void applyGuarded(viewer::Session& session, const Inbound& in, LoopState& ls, const Post& post) {
  try {
    apply(session, in, ls, post);
  } catch (const std::exception& e) {
    logLine("client " + std::to_string(in.client) + ": a message failed and was dropped: " + printable(e.what(), 160));
  }
}

void publishStatus(viewer::Session& session, SharedState& state, const LoopState& ls) {
  SessionStatus s;
  s.t = session.playback().time();
  s.playing = session.playback().playing();
  s.generation = session.generation();
  s.complete = session.status().complete;
  s.width = session.width();
  s.height = session.height();
  s.frames_rendered = ls.frames;
  s.events_applied = ls.events;
  s.message = session.video().progress().result.empty() ? session.message() : session.video().progress().result;
  for (const std::string& o : session.edits().overrides()) {
    const size_t eq = o.find('=');
    s.edits[o.substr(0, eq)] = eq == std::string::npos ? "" : o.substr(eq + 1);
  }
  s.widgets = session.widgets();
  std::lock_guard lock(state.status_mutex);
  state.status = std::move(s);
}

}  // namespace

void runSessionLoop(viewer::Session& session, SharedState& state, const LoopOptions& options, const Post& post) {
  LoopState ls;
  auto last_list = Clock::time_point{};
  bool join = false;  // this pass' picture goes out even if unchanged
  frontend::LoopHooks<Inbound> hooks;
  hooks.apply = [&](viewer::Session& s, Inbound& in) { applyGuarded(s, in, ls, post); };
  // a frame when someone watches and the picture may have changed ...
  hooks.wants_frame = [&](viewer::Session& s) {
    join = state.render_now.exchange(false);
    return state.clients > 0 && (join || s.needsRender());
  };
  // ... sent only if it did
  hooks.present = [&](viewer::Session&, const image::Image& img) {
    ++ls.frames;
    if (join || !ls.last || !samePicture(img, *ls.last)) {
      ls.last = std::make_shared<const image::Image>(img);
      state.to_encoder.put(RawFrame{ls.last, ls.acks, ++ls.frame_number});
      ls.unanswered.clear();
    }
  };
  hooks.after = [&](viewer::Session& s, Clock::time_point now) {
    // the output directory, for the downloads the page offers
    if (now - last_list > std::chrono::milliseconds(500)) {
      last_list = now;
      std::vector<std::string> skipped;
      std::vector<ExportFile> files = listExports(options.out_dir, &skipped);
      logSkipped(skipped, ls.skipped_logged);
      if (files != ls.files) {
        ls.files = std::move(files);
        post([json = filesJson(ls.files)](Hub& hub) { hub.textAll(json); });
      }
    }
    // pings the picture did not change for are answered without a frame
    if (!ls.unanswered.empty()) {
      post([acks = ls.unanswered](Hub& hub) { hub.acks(acks); });
      ls.unanswered.clear();
    }
    publishStatus(s, state, ls);
  };
  frontend::runLoop(session, state.inbox, state.stop, options.max_fps, hooks);
}

void runEncoderLoop(SharedState& state, const LoopOptions& options, const Post& post) {
  JpegEncoder jpeg(options.jpeg_quality);
  output::H264StreamOptions stream_options;
  stream_options.crf = options.h264_crf;
  stream_options.preset = options.h264_preset;
  std::optional<output::H264Stream> h264;  // open while some client wants H.264 (x264 is tens of MB)
  while (!state.stop) {
    std::optional<RawFrame> raw = state.to_encoder.wait(std::chrono::milliseconds(100));
    if (state.h264_clients == 0) h264.reset();
    if (!raw) continue;
    // each picture once per codec that some client wants (an IDR asked for is taken first)
    EncodedFrame f;
    const bool idr = state.want_idr.exchange(false);
    if (state.jpeg_clients > 0) f.jpeg = std::make_shared<const std::string>(jpeg.encode(*raw->image));
    if (state.h264_clients > 0) {
      if (!h264) h264.emplace(stream_options);
      output::H264Packet p = h264->encode(*raw->image, idr);
      f.h264 = std::make_shared<const std::string>(std::move(p.bytes));
      f.key = p.key;
    }
    f.image = raw->image;
    f.acks = std::move(raw->acks);
    f.number = raw->number;
    post([f = std::move(f)](Hub& hub) mutable { hub.frame(std::move(f)); });
  }
}

}  // namespace ambient::web
