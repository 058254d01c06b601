#pragma once
// FrameChain: one H.264 client's frames on their way out. A delta frame can be decoded only
// after every frame since the last IDR, so frames wait in order (no latest-wins). At most
// `capacity` wait: a frame that arrives at a full chain drops the whole chain, and from then
// on nothing is queued until the next IDR, which the caller asks the encoder for. An IDR
// replaces whatever waits (it needs none of it). So the client never gets a broken chain.
// Not thread-safe: the network thread's.
#include <cstddef>
#include <deque>
#include <memory>

#include "web/hub.h"

namespace ambient::web {

class FrameChain {
 public:
  explicit FrameChain(size_t capacity) : capacity_(capacity) {}

  struct Put {
    long dropped = 0;        // frames that will not be sent (this one included)
    bool want_key = false;   // the chain broke here: ask for an IDR
  };
  // Queues `frame` (an H.264 one) if the client can decode it after those queued.
  Put put(std::shared_ptr<const EncodedFrame> frame) {
    Put r;
    if (frame->key) {
      r.dropped = long(frames_.size());
      frames_.clear();
      broken_ = false;
    } else if (broken_) {
      r.dropped = 1;
      return r;
    } else if (frames_.size() >= capacity_) {
      r.dropped = long(frames_.size()) + 1;
      frames_.clear();
      broken_ = true;
      r.want_key = true;
      return r;
    }
    frames_.push_back(std::move(frame));
    return r;
  }

  // The oldest frame, or null.
  std::shared_ptr<const EncodedFrame> take() {
    if (frames_.empty()) return nullptr;
    auto f = std::move(frames_.front());
    frames_.pop_front();
    return f;
  }

  // Forgets everything; the next frame sent must be an IDR.
  void reset() {
    frames_.clear();
    broken_ = true;
  }
  size_t size() const { return frames_.size(); }

 private:
  size_t capacity_;
  std::deque<std::shared_ptr<const EncodedFrame>> frames_;
  bool broken_ = true;  // nothing decodable yet: wait for an IDR
};

}  // namespace ambient::web
