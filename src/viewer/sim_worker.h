#pragma once
// SimWorker: the session's simulation thread. It runs the scene on the timeline's sample grid
// from t = 0 to t_end, ahead of the playhead, appending each sample to the history. start()
// replaces the running job at once (the latest edit wins); the old run stops at its next step.
// branch() continues a run from one of its samples with other parameters instead of from t = 0.
#include <atomic>
#include <memory>
#include <vector>

#include "viewer/run_history.h"
#include "viewer/latest_job.h"

namespace ambient::viewer {

// the parameters of a run from one of its samples on: `spec` applies after sample `from`
// (0 with the first segment: from the start)
struct RunSegment {
  scene::SceneSpec spec;
  long from = 0;
};

class SimWorker {
 public:
  explicit SimWorker(RunHistory& history);
  ~SimWorker();  // stops the run and joins the thread
  SimWorker(const SimWorker&) = delete;
  SimWorker& operator=(const SimWorker&) = delete;

  // Resets the history to `generation` now and simulates `spec` into it on the thread.
  void start(const scene::SceneSpec& spec, long generation);
  // Keeps the first `keep` samples of the history as `generation` and simulates the segments
  // (in order of `from`, the same sample grid) into it from there: the samples before `keep`
  // are computed again, not stored, so the state carried into the branch is the very one the
  // history holds. When the system cannot continue with a segment's parameters, the history is
  // emptied (status branch_refused) and the last segment is simulated from t = 0.
  void branch(std::vector<RunSegment> segments, long generation, long keep);
  // Simulation cost of the runs so far (right-hand side evaluations), for the benchmark.
  long rhsEvaluations() const { return rhs_.load(); }

 private:
  struct Job {
    std::vector<RunSegment> segments;
    long generation;
    long keep = 0;  // samples the history holds already
  };
  void runUnlessStopped(const Job& job);  // run, ended by a stop request
  void run(const Job& job);
  void simulate(const Job& job);

  RunHistory& history_;
  std::atomic<long> latest_{0};  // generation of the newest job
  std::atomic<long> rhs_{0};
  std::unique_ptr<LatestJobThread<Job>> thread_;
};

}  // namespace ambient::viewer
