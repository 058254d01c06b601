#pragma once
// SessionThread: the thread a front-end's session lives on. It makes the viewer::Session
// there (the session owns an OSMesa context, which belongs to the thread that made it), runs
// the front-end's body with it (frontend/session_loop.h's runLoop, as a rule) and keeps what
// the body or the session's constructor threw, for the front-end to rethrow on its own thread.
#include <atomic>
#include <exception>
#include <functional>
#include <thread>

#include "viewer/session.h"

namespace ambient::frontend {

class SessionThread {
 public:
  using Body = std::function<void(viewer::Session&)>;
  // called on the session thread when the body returned or threw (the error, or null)
  using OnExit = std::function<void(std::exception_ptr)>;

  // Starts the thread: Session(options), then body(session), then on_exit.
  SessionThread(viewer::SessionOptions options, Body body, OnExit on_exit = {});
  ~SessionThread();  // joins
  SessionThread(const SessionThread&) = delete;
  SessionThread& operator=(const SessionThread&) = delete;

  // The session was made (the body runs or has run).
  bool ready() const { return ready_; }
  // The thread has ended (the body returned, or something threw).
  bool ended() const { return ended_; }
  // Waits for the thread; the body must have been told to return (its stop flag).
  void join();
  // After join(): what was thrown on the thread, or null.
  std::exception_ptr error() const { return error_; }

 private:
  std::atomic<bool> ready_{false}, ended_{false};
  std::exception_ptr error_;
  std::thread thread_;
};

}  // namespace ambient::frontend
