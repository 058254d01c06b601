#pragma once
// History: every sample of the current run, in time order, shared between the simulation
// thread (which appends) and the UI (which reads under the same short lock). An edit starts a
// new generation; appends of an older generation are refused, so stale results never show.
#include <condition_variable>
#include <mutex>
#include <string>
#include <vector>

#include "viewer/scene_adapter.h"

namespace ambient::viewer {

struct HistoryStatus {
  long generation = 0;
  long samples = 0;         // samples held
  bool complete = false;    // the run reached t_end (or failed)
  std::string error;        // why the run stopped early ("" = it did not)
  double simulated_t = 0;   // s, time of the last sample
  long kept = 0;            // samples kept from the run before (a branch), 0 = simulated from t = 0
  bool branch_refused = false;  // a branch was asked for but the system could not continue: from t = 0
};

// What a reader sees under the lock.
struct HistoryData {
  const std::vector<Sample>& samples;
  const std::vector<std::vector<double>>& rows;  // the row of each sample (diagnosticColumns)
  const std::vector<double>& steps;              // s, the integrator's last step at each sample
  const HistoryStatus& status;
};

class History {
 public:
  // Empties the history for `generation` (newer than any before).
  void reset(long generation);
  // Starts `generation` with the first `keep` samples of the current one (a branch).
  void branch(long generation, long keep);
  // Drops every sample of `generation` (still current) and marks it refused as a branch.
  void refuseBranch(long generation);
  // Appends a sample of `generation` with the integrator's last step there (s); false (and
  // nothing stored) when that generation is stale.
  bool append(long generation, Sample sample, double step_s = 0);
  // Marks `generation` complete, with `error` when it stopped early.
  void finish(long generation, const std::string& error);

  HistoryStatus status() const;
  // Calls read(const HistoryData&) under the lock; keep it short (the simulation waits).
  template <class Read>
  void read(Read&& read) const {
    std::lock_guard lock(mutex_);
    read(HistoryData{samples_, rows_, steps_, status_});
  }
  // Blocks until `generation` holds more than `index` samples or is complete, at most
  // `timeout_s` seconds; true when the sample is there (tests and benchmarks).
  bool waitForSample(long generation, long index, double timeout_s) const;
  // Blocks until `generation` is complete, at most `timeout_s` seconds.
  bool waitForComplete(long generation, double timeout_s) const;

 private:
  void clear(long generation);  // under the lock

  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::vector<Sample> samples_;
  std::vector<std::vector<double>> rows_;
  std::vector<double> steps_;
  HistoryStatus status_;
};

}  // namespace ambient::viewer
