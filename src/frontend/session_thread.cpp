// The session's thread: make, run, keep the error.
#include "frontend/session_thread.h"

#include <utility>

namespace ambient::frontend {

SessionThread::SessionThread(viewer::SessionOptions options, Body body, OnExit on_exit)
    : thread_([this, options = std::move(options), body = std::move(body), on_exit = std::move(on_exit)] {
        // the session's destructor runs on this thread too (it releases the GL context)
        try {
          viewer::Session session(options);
          ready_ = true;
          body(session);
        } catch (...) {
          error_ = std::current_exception();
        }
        ended_ = true;
        if (on_exit) on_exit(error_);
      }) {}

SessionThread::~SessionThread() { join(); }

void SessionThread::join() {
  if (thread_.joinable()) thread_.join();
}

}  // namespace ambient::frontend
