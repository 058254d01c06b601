// The simulation thread: one job at a time, abandoned as soon as a newer one arrives.
#include "viewer/sim_worker.h"

#include <algorithm>

namespace ambient::viewer {

SimWorker::SimWorker(History& history) : history_(history), thread_([this] { loop(); }) {}

SimWorker::~SimWorker() {
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
    latest_ = -1;  // makes a running job stale
  }
  wake_.notify_all();
  thread_.join();
}

void SimWorker::start(const scene::SceneSpec& spec, long generation) {
  history_.reset(generation);
  {
    std::lock_guard lock(mutex_);
    pending_ = Job{spec, generation};
    latest_ = generation;
  }
  wake_.notify_all();
}

void SimWorker::loop() {
  for (;;) {
    std::optional<Job> job;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return quit_ || pending_; });
      if (quit_) return;
      job.swap(pending_);
    }
    run(*job);
  }
}

void SimWorker::run(const Job& job) {
  // the grid `ambient render` samples trails on, up to t_end exactly, so that the history holds
  // the very states a render of the same scene computes
  const Timeline tl = Timeline::of(job.spec);
  const std::unique_ptr<Stepper> run = makeStepper(job.spec);
  Stepper& stepper = *run;
  std::string error;
  for (long k = 0;; ++k) {
    if (latest_.load() != job.generation) break;
    const double t = std::min(tl.sampleTime(k), tl.t_end);
    if (!stepper.advanceTo(t)) {
      error = "simulation failed: " + stepper.failure();
      break;
    }
    if (!history_.append(job.generation, stepper.sample())) break;
    if (t >= tl.t_end) break;
  }
  rhs_ += stepper.rhsEvaluations();
  history_.finish(job.generation, error);
}

}  // namespace ambient::viewer
