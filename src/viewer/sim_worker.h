#pragma once
// SimWorker: the session's simulation thread. It runs the scene on the timeline's sample grid
// from t = 0 to t_end, ahead of the playhead, appending each sample to the history. start()
// replaces the running job at once (the latest edit wins); the old run stops at its next step.
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>

#include "viewer/history.h"

namespace ambient::viewer {

class SimWorker {
 public:
  explicit SimWorker(History& history);
  ~SimWorker();  // stops the run and joins the thread
  SimWorker(const SimWorker&) = delete;
  SimWorker& operator=(const SimWorker&) = delete;

  // Resets the history to `generation` now and simulates `spec` into it on the thread.
  void start(const scene::SceneSpec& spec, long generation);
  // Simulation cost of the runs so far (right-hand side evaluations), for the benchmark.
  long rhsEvaluations() const { return rhs_.load(); }

 private:
  struct Job {
    scene::SceneSpec spec;
    long generation;
  };
  void loop();
  void run(const Job& job);

  History& history_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<Job> pending_;
  bool quit_ = false;
  std::atomic<long> latest_{0};  // generation of the newest job
  std::atomic<long> rhs_{0};
  std::thread thread_;
};

}  // namespace ambient::viewer
