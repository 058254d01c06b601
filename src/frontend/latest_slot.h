#pragma once
// LatestSlot: back-pressure without a queue. A producer puts values faster than a consumer
// takes them; the slot holds only the newest, so a slow consumer (a client on a slow tunnel,
// the JPEG encoder behind the renderer) always gets the latest picture and never a backlog of
// stale ones. Thread-safe; wait() blocks a consumer thread until a value or a timeout.
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <utility>

namespace ambient::frontend {

template <class T>
class LatestSlot {
 public:
  // Stores `value`; returns true if it replaced one nobody took (that one is dropped).
  bool put(T value) {
    bool replaced = false;
    {
      std::lock_guard lock(mutex_);
      replaced = value_.has_value();
      value_ = std::move(value);
      if (replaced) ++dropped_;
    }
    ready_.notify_one();
    return replaced;
  }

  // The newest value, emptying the slot; nothing if it is empty.
  std::optional<T> take() {
    std::lock_guard lock(mutex_);
    std::optional<T> out = std::move(value_);
    value_.reset();
    return out;
  }

  // take(), waiting at most `timeout` for a value.
  template <class Rep, class Period>
  std::optional<T> wait(std::chrono::duration<Rep, Period> timeout) {
    std::unique_lock lock(mutex_);
    ready_.wait_for(lock, timeout, [&] { return value_.has_value(); });
    std::optional<T> out = std::move(value_);
    value_.reset();
    return out;
  }

  bool empty() const {
    std::lock_guard lock(mutex_);
    return !value_.has_value();
  }
  long dropped() const {
    std::lock_guard lock(mutex_);
    return dropped_;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::optional<T> value_;
  long dropped_ = 0;
};

}  // namespace ambient::frontend
