#pragma once
// LatestJobThread: a thread that runs posted jobs one at a time, where only the newest posted
// job matters: a job posted while another waits replaces it. The running job learns that it
// is stale from its owner (a generation counter it compares), so it can stop early.
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>

namespace ambient::viewer {

template <class Job>
class LatestJobThread {
 public:
  explicit LatestJobThread(std::function<void(const Job&)> run) : run_(std::move(run)), thread_([this] { loop(); }) {}
  // Joins after the running job returns (its owner makes it stale first).
  ~LatestJobThread() {
    {
      std::lock_guard lock(mutex_);
      quit_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }
  LatestJobThread(const LatestJobThread&) = delete;
  LatestJobThread& operator=(const LatestJobThread&) = delete;

  void post(Job job) {
    {
      std::lock_guard lock(mutex_);
      pending_ = std::move(job);
    }
    wake_.notify_all();
  }

 private:
  void loop() {
    for (;;) {
      std::optional<Job> job;
      {
        std::unique_lock lock(mutex_);
        wake_.wait(lock, [&] { return quit_ || pending_; });
        if (quit_) return;
        job.swap(pending_);
      }
      run_(*job);
    }
  }

  std::function<void(const Job&)> run_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<Job> pending_;
  bool quit_ = false;
  std::thread thread_;  // last: starts once the rest is built
};

}  // namespace ambient::viewer
