// The shared history of the current run.
#include "viewer/history.h"

#include <algorithm>
#include <chrono>

namespace ambient::viewer {

void History::clear(long generation) {
  samples_.clear();
  rows_.clear();
  steps_.clear();
  status_ = HistoryStatus();
  status_.generation = generation;
}

void History::reset(long generation) {
  std::lock_guard lock(mutex_);
  clear(generation);
  changed_.notify_all();
}

void History::branch(long generation, long keep) {
  std::lock_guard lock(mutex_);
  keep = std::clamp<long>(keep, 0, static_cast<long>(samples_.size()));
  samples_.resize(keep);
  rows_.resize(keep);
  steps_.resize(keep);
  status_ = HistoryStatus();
  status_.generation = generation;
  status_.samples = keep;
  status_.kept = keep;
  if (keep > 0) status_.simulated_t = sampleTime(samples_.back());
  changed_.notify_all();
}

void History::refuseBranch(long generation) {
  std::lock_guard lock(mutex_);
  if (generation != status_.generation) return;
  clear(generation);
  status_.branch_refused = true;
  changed_.notify_all();
}

bool History::append(long generation, Sample sample, double step_s) {
  std::vector<double> row = sample.row;  // copied outside the lock
  std::lock_guard lock(mutex_);
  if (generation != status_.generation || status_.complete) return false;
  status_.simulated_t = sampleTime(sample);
  samples_.push_back(std::move(sample));
  rows_.push_back(std::move(row));
  steps_.push_back(step_s);
  status_.samples = static_cast<long>(samples_.size());
  changed_.notify_all();
  return true;
}

void History::finish(long generation, const std::string& error) {
  std::lock_guard lock(mutex_);
  if (generation != status_.generation) return;
  status_.complete = true;
  status_.error = error;
  changed_.notify_all();
}

HistoryStatus History::status() const {
  std::lock_guard lock(mutex_);
  return status_;
}

bool History::waitForSample(long generation, long index, double timeout_s) const {
  std::unique_lock lock(mutex_);
  changed_.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] {
    return status_.generation != generation || status_.samples > index || status_.complete;
  });
  return status_.generation == generation && status_.samples > index;
}

bool History::waitForComplete(long generation, double timeout_s) const {
  std::unique_lock lock(mutex_);
  changed_.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] {
    return status_.generation != generation || status_.complete;
  });
  return status_.generation == generation && status_.complete;
}

}  // namespace ambient::viewer
