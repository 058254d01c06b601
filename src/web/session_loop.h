#pragma once
// The two threads behind the network: the session thread (it owns the viewer::Session and its
// OSMesa context: applies the clients' messages, ticks, renders when the picture may have
// changed, and hands a changed picture to the encoder) and the encoder thread (JPEG and/or
// H.264, as the clients want, then the frame to the hub on the network thread). Neither blocks the network; the renderer never
// waits for the encoder (the newest picture replaces one the encoder has not taken).
#include <functional>
#include <string>

#include "viewer/session.h"
#include "web/hub.h"

namespace ambient::web {

// runs `task` on the network thread (asio::post)
using Post = std::function<void(std::function<void(Hub&)>)>;

struct LoopOptions {
  std::string out_dir;          // listed for downloads twice a second
  int jpeg_quality = 85;
  double max_fps = 60;          // frames a second the session renders at most
  int h264_crf = 23;            // x264 CRF of the H.264 stream
  std::string h264_preset = "superfast";
};

// Until state.stop: the session thread's loop (frontend::runLoop with the web's hooks: a
// client's message applied, a changed picture to the encoder, the status and the downloads
// published). Throws what the session throws.
void runSessionLoop(viewer::Session& session, SharedState& state, const LoopOptions& options, const Post& post);
// Until state.stop: the encoder thread's loop.
void runEncoderLoop(SharedState& state, const LoopOptions& options, const Post& post);

}  // namespace ambient::web
