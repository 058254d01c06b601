#pragma once
// RunHistory: the samples of the current run, in time order, passed from the simulation thread
// (which appends) to the session's thread (which reads). Each sample is stored once, its row
// inside it. The simulation appends to a short pending list under a lock; a read takes that
// list into the reader's own store under the lock and then reads without it, so a frame is
// built while the simulation goes on appending. An edit starts a new generation; appends of an
// older generation are refused, so stale results never show. The history holds at most a cap
// of bytes: past it, the oldest samples are dropped (status().dropped says how many).
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <string>
#include <vector>

#include "viewer/history_rows.h"
#include "viewer/scene_adapter.h"

namespace ambient::viewer {

struct HistoryStatus {
  long generation = 0;
  long samples = 0;         // samples simulated: the sample grid's index bound (dropped ones too)
  bool complete = false;    // the run reached t_end (or failed)
  std::string error;        // why the run stopped early ("" = it did not)
  double simulated_t = 0;   // s, time of the last sample
  long kept = 0;            // samples kept from the run before (a branch), 0 = simulated from t = 0
  bool branch_refused = false;  // a branch was asked for but the system could not continue: from t = 0
  long dropped = 0;         // the oldest samples dropped to stay under the cap: samples[0] is sample `dropped`
  size_t bytes = 0;         // bytes held (RunHistory::bytesOf of every sample kept)
};

// What a reader sees: the samples kept, sample i being sample status.dropped + i of the grid.
struct HistoryData {
  const std::vector<Sample>& samples;
  HistoryRows rows;                   // the row of each sample (diagnosticColumns)
  const std::vector<double>& steps;   // s, the integrator's last step at each sample
  const HistoryStatus& status;
};

class RunHistory {
 public:
  static constexpr size_t kDefaultCapBytes = size_t(256) << 20;  // 256 MiB
  // A history of at most `cap_bytes` (at least one sample is always kept).
  explicit RunHistory(size_t cap_bytes = kDefaultCapBytes) : cap_(cap_bytes) {}

  // --- the reader's thread (the session's)
  // Empties the history for `generation` (newer than any before).
  void reset(long generation);
  // Starts `generation` with the first `keep` samples of the current one (a branch).
  void branch(long generation, long keep);
  // Calls read(const HistoryData&) with the samples so far, outside the lock.
  template <class Read>
  void read(Read&& read) const {
    sync();
    read(HistoryData{samples_, HistoryRows(samples_), steps_, seen_});
  }

  // --- the simulation thread
  // Drops every sample of `generation` (still current) and marks it refused as a branch.
  void refuseBranch(long generation);
  // Appends a sample of `generation` with the integrator's last step there (s); false (and
  // nothing stored) when that generation is stale. Past the cap, drops the oldest samples
  // down to three quarters of it.
  bool append(long generation, Sample sample, double step_s = 0);
  // Marks `generation` complete, with `error` when it stopped early.
  void finish(long generation, const std::string& error);

  // --- any thread
  HistoryStatus status() const;
  size_t capBytes() const { return cap_; }
  // Blocks until `generation` holds more than `index` samples or is complete, at most
  // `timeout_s` seconds; true when the sample is there (tests and benchmarks).
  bool waitForSample(long generation, long index, double timeout_s) const;
  // Blocks until `generation` is complete, at most `timeout_s` seconds.
  bool waitForComplete(long generation, double timeout_s) const;
  // bytes a sample takes here: its record, its row and its step (the system's state behind
  // Sample::state is opaque and not counted)
  static size_t bytesOf(const Sample& s) { return sizeof(Sample) + s.row.capacity() * sizeof(double) + sizeof(double); }

 private:
  void sync() const;         // moves the pending samples to the reader, under the lock
  void syncLocked() const;
  void trimLocked();         // drops the oldest samples past the cap

  size_t cap_;
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  // shared, under mutex_: the samples not yet read (from sample synced_ on), the bytes of
  // every sample held (from sample status_.dropped on), the status
  mutable std::vector<Sample> pending_;
  mutable std::vector<double> pending_steps_;
  mutable long synced_ = 0;
  mutable bool clear_reader_ = false;  // a refused branch: the reader's samples go at its next read
  std::deque<size_t> sizes_;
  HistoryStatus status_;
  // the reader's store (sample reader_first_ on), touched on the reader's thread only
  mutable std::vector<Sample> samples_;
  mutable std::vector<double> steps_;
  mutable long reader_first_ = 0;
  mutable HistoryStatus seen_;
};

}  // namespace ambient::viewer
