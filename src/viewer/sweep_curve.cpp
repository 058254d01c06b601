// The sweep thread: one job at a time, one value at a time, abandoned when a newer job arrives.
#include "viewer/sweep_curve.h"

#include <exception>

#include "study/metric.h"

namespace ambient::viewer {

SweepCurve::SweepCurve() : thread_(std::make_unique<LatestJobThread<Job>>([this](const Job& job) { run(job); })) {}

SweepCurve::~SweepCurve() {
  latest_ = -1;  // the running job stops after its point
  thread_.reset();
}

bool SweepCurve::start(std::shared_ptr<const scene::SceneDocument> doc, const std::vector<std::string>& sets,
                       const scene::SweepSpec& sweep) {
  if (started_ && doc == doc_ && sets == sets_) return false;
  started_ = true;
  doc_ = doc;
  sets_ = sets;
  long id = 0;
  {
    std::lock_guard lock(mutex_);
    id = progress_.job + 1;
    latest_ = id;
    progress_ = SweepProgress{id, 0, static_cast<long>(sweep.values.size()), true, false, ""};
    results_.clear();
  }
  thread_->post(Job{std::move(doc), sets, sweep, id});
  return true;
}

void SweepCurve::cancel() {
  // a cancelled curve is computed again by the next start(), even with the same overrides
  started_ = false;
  std::lock_guard lock(mutex_);
  if (!progress_.running) return;
  latest_ = 0;
  progress_.running = false;
  progress_.canceled = true;
}

SweepProgress SweepCurve::progress() const {
  std::lock_guard lock(mutex_);
  return progress_;
}

std::vector<std::vector<double>> SweepCurve::results() const {
  std::lock_guard lock(mutex_);
  return results_;
}

void SweepCurve::run(const Job& job) {
  // each value: its scene (validated as `ambient sweep` does), its metric, then the result is
  // stored unless a newer job (or a cancel) came meanwhile
  for (size_t i = 0; i < job.sweep.values.size(); ++i) {
    if (latest_.load() != job.id) return;
    std::vector<double> row;
    std::string error;
    try {
      row = study::evaluateMetric(study::sweepPointSpec(*job.doc, job.sets, job.sweep, job.sweep.values[i]));
    } catch (const std::exception& e) {
      error = e.what();
    }
    std::lock_guard lock(mutex_);
    if (latest_.load() != job.id) return;
    if (!error.empty()) {
      progress_.error = error;
      progress_.running = false;
      return;
    }
    results_.push_back(std::move(row));
    progress_.done = static_cast<long>(results_.size());
  }
  std::lock_guard lock(mutex_);
  if (latest_.load() == job.id) progress_.running = false;
}

}  // namespace ambient::viewer
