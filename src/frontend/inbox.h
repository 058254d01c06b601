#pragma once
// Inbox: what a front-end sends its session thread (input events, a page's messages), in
// order. Bounded: a full inbox refuses the newest message, so a stalled session thread never
// makes memory grow (the limit is far above what a window or the web's rate limits send).
// Thread-safe: any thread pushes, the session thread drains and sleeps on it.
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <vector>

namespace ambient::frontend {

template <class T>
class Inbox {
 public:
  static constexpr size_t kDefaultCapacity = 4096;
  explicit Inbox(size_t capacity = kDefaultCapacity) : capacity_(capacity) {}

  // Queues `item`; false (and `item` dropped) when `capacity` wait already.
  bool push(T item) {
    {
      std::lock_guard lock(mutex_);
      if (items_.size() >= capacity_) return false;
      items_.push_back(std::move(item));
    }
    arrived_.notify_one();
    return true;
  }

  // Sleeps until `until` or the next message, whichever is first (input is shown at once).
  void waitUntil(std::chrono::steady_clock::time_point until) {
    std::unique_lock lock(mutex_);
    arrived_.wait_until(lock, until, [&] { return !items_.empty(); });
  }

  // Everything queued, oldest first, and the inbox empty.
  std::vector<T> drain() {
    std::lock_guard lock(mutex_);
    std::vector<T> out;
    out.swap(items_);
    return out;
  }

  size_t capacity() const { return capacity_; }

 private:
  const size_t capacity_;
  std::mutex mutex_;
  std::condition_variable arrived_;
  std::vector<T> items_;
};

}  // namespace ambient::frontend
