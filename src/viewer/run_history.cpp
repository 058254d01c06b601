// The history of the current run: the simulation's pending samples, the reader's store, the cap.
#include "viewer/run_history.h"

#include <algorithm>
#include <chrono>
#include <iterator>

namespace ambient::viewer {

void RunHistory::reset(long generation) {
  // the reader's thread: its store can go at once
  std::lock_guard lock(mutex_);
  samples_.clear();
  steps_.clear();
  pending_.clear();
  pending_steps_.clear();
  sizes_.clear();
  status_ = HistoryStatus();
  status_.generation = generation;
  synced_ = reader_first_ = 0;
  clear_reader_ = false;
  seen_ = status_;
  changed_.notify_all();
}

void RunHistory::branch(long generation, long keep) {
  // the reader's thread: every sample so far into its store, then the first `keep` of them
  std::lock_guard lock(mutex_);
  syncLocked();
  keep = std::clamp<long>(keep, status_.dropped, status_.samples);
  const size_t held = static_cast<size_t>(keep - status_.dropped);
  samples_.resize(held);
  steps_.resize(held);
  sizes_.resize(held);
  const long dropped = status_.dropped;
  status_ = HistoryStatus();
  status_.generation = generation;
  status_.samples = status_.kept = keep;
  status_.dropped = dropped;
  for (size_t b : sizes_) status_.bytes += b;
  if (!samples_.empty()) status_.simulated_t = sampleTime(samples_.back());
  synced_ = keep;
  seen_ = status_;
  changed_.notify_all();
}

void RunHistory::refuseBranch(long generation) {
  // the simulation's thread: the reader drops its store at its next read
  std::lock_guard lock(mutex_);
  if (generation != status_.generation) return;
  pending_.clear();
  pending_steps_.clear();
  sizes_.clear();
  status_ = HistoryStatus();
  status_.generation = generation;
  status_.branch_refused = true;
  synced_ = 0;
  clear_reader_ = true;
  changed_.notify_all();
}

bool RunHistory::append(long generation, Sample sample, double step_s) {
  const size_t bytes = bytesOf(sample);
  std::lock_guard lock(mutex_);
  if (generation != status_.generation || status_.complete) return false;
  status_.simulated_t = sampleTime(sample);
  pending_.push_back(std::move(sample));
  pending_steps_.push_back(step_s);
  sizes_.push_back(bytes);
  status_.bytes += bytes;
  ++status_.samples;
  if (status_.bytes > cap_) trimLocked();
  changed_.notify_all();
  return true;
}

void RunHistory::trimLocked() {
  // the oldest samples go down to 3/4 of the cap (not one a sample: the reader's store moves
  // its samples up once per trim); those still pending go now, the reader's at its next read
  while (status_.bytes > cap_ / 4 * 3 && sizes_.size() > 1) {
    status_.bytes -= sizes_.front();
    sizes_.pop_front();
    ++status_.dropped;
  }
  if (status_.dropped > synced_) {
    const auto n = static_cast<std::ptrdiff_t>(status_.dropped - synced_);
    pending_.erase(pending_.begin(), pending_.begin() + n);
    pending_steps_.erase(pending_steps_.begin(), pending_steps_.begin() + n);
    synced_ = status_.dropped;
  }
}

void RunHistory::finish(long generation, const std::string& error) {
  std::lock_guard lock(mutex_);
  if (generation != status_.generation) return;
  status_.complete = true;
  status_.error = error;
  changed_.notify_all();
}

void RunHistory::sync() const {
  std::lock_guard lock(mutex_);
  syncLocked();
}

void RunHistory::syncLocked() const {
  // the reader's store becomes samples [status_.dropped, status_.samples): drop what the cap
  // dropped from its front, then take the pending samples (moved, not copied)
  if (clear_reader_) samples_.clear(), steps_.clear(), clear_reader_ = false;
  const long drop = std::clamp<long>(status_.dropped - reader_first_, 0, static_cast<long>(samples_.size()));
  samples_.erase(samples_.begin(), samples_.begin() + drop);
  steps_.erase(steps_.begin(), steps_.begin() + drop);
  reader_first_ = samples_.empty() ? synced_ : reader_first_ + drop;
  std::move(pending_.begin(), pending_.end(), std::back_inserter(samples_));
  steps_.insert(steps_.end(), pending_steps_.begin(), pending_steps_.end());
  pending_.clear();
  pending_steps_.clear();
  synced_ = status_.samples;
  seen_ = status_;
}

HistoryStatus RunHistory::status() const {
  std::lock_guard lock(mutex_);
  return status_;
}

bool RunHistory::waitForSample(long generation, long index, double timeout_s) const {
  std::unique_lock lock(mutex_);
  changed_.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] {
    return status_.generation != generation || status_.samples > index || status_.complete;
  });
  return status_.generation == generation && status_.samples > index;
}

bool RunHistory::waitForComplete(long generation, double timeout_s) const {
  std::unique_lock lock(mutex_);
  changed_.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] {
    return status_.generation != generation || status_.complete;
  });
  return status_.generation == generation && status_.complete;
}

}  // namespace ambient::viewer
