#pragma once
// The session thread's loop, the one every front-end runs (the window, the web server): the
// messages that arrived are applied in order, the session ticks by the wall time since the
// last pass, renders when the front-end wants a picture (by default: when it may have
// changed) and hands the picture on; then the loop sleeps until the next frame time or the
// next message, whichever is first (input is shown at once). What differs between front-ends
// (what a message does, where a picture goes, what is published after a pass) comes in
// through LoopHooks.
#include <atomic>
#include <chrono>
#include <functional>

#include "frontend/inbox.h"
#include "image/image.h"
#include "viewer/session.h"

namespace ambient::frontend {

using Clock = std::chrono::steady_clock;

template <class Message>
struct LoopHooks {
  // one message from the inbox, in the order they came (required)
  std::function<void(viewer::Session&, Message&)> apply;
  // whether to render this pass; empty: when the session says the picture may have changed
  std::function<bool(viewer::Session&)> wants_frame;
  // a rendered picture (valid until the next render): copy it into a newest-image slot
  // (latest_slot.h) or pass it on (required)
  std::function<void(viewer::Session&, const image::Image&)> present;
  // after each pass, at the time it began (optional): status, periodic chores
  std::function<void(viewer::Session&, Clock::time_point)> after;
};

// Runs passes until `stop` is set, at most `max_fps` of them a second unless messages come
// sooner. Throws what the session or a hook throws.
template <class Message>
void runLoop(viewer::Session& session, Inbox<Message>& inbox, const std::atomic<bool>& stop, double max_fps,
             const LoopHooks<Message>& hooks) {
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / max_fps));
  auto last_tick = Clock::now();
  while (!stop) {
    // the messages, then the session's own time
    const auto now = Clock::now();
    for (Message& m : inbox.drain()) hooks.apply(session, m);
    session.tick(std::chrono::duration<double>(now - last_tick).count());
    last_tick = now;
    // a picture when the front-end wants one
    if (hooks.wants_frame ? hooks.wants_frame(session) : session.needsRender()) hooks.present(session, session.render());
    if (hooks.after) hooks.after(session, now);
    inbox.waitUntil(now + period);
  }
}

}  // namespace ambient::frontend
