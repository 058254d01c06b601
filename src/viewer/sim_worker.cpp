// The simulation thread: one job at a time, abandoned as soon as a newer one arrives.
#include "viewer/sim_worker.h"

#include <algorithm>
#include <exception>
#include <string>

#include "sim/stop.h"

namespace ambient::viewer {

SimWorker::SimWorker(RunHistory& history)
    : history_(history), thread_(std::make_unique<LatestJobThread<Job>>([this](const Job& job) { runUnlessStopped(job); })) {}

SimWorker::~SimWorker() {
  latest_ = -1;  // makes a running job stale
  thread_.reset();
}

void SimWorker::start(const scene::SceneSpec& spec, long generation) {
  history_.reset(generation);
  latest_ = generation;
  thread_->post(Job{{RunSegment{spec, 0}}, generation, 0});
}

void SimWorker::branch(std::vector<RunSegment> segments, long generation, long keep) {
  history_.branch(generation, keep);
  latest_ = generation;
  thread_->post(Job{std::move(segments), generation, keep});
}

void SimWorker::runUnlessStopped(const Job& job) {
  // a stop request (SIGINT/SIGTERM, sim/stop.h) ends the run between two steps; Stopped must
  // not leave the thread (std::terminate), the front-end sees the request and exits itself
  try {
    run(job);
  } catch (const sim::Stopped& e) {
    history_.finish(job.generation, e.what());
  }
}

void SimWorker::run(const Job& job) {
  // a model that throws (a scene it cannot run, past the validator) fails the run as a failed
  // step does, instead of ending the thread and with it the program
  try {
    simulate(job);
  } catch (const std::exception& e) {
    history_.finish(job.generation, std::string("simulation failed: ") + e.what());
  }
}

void SimWorker::simulate(const Job& job) {
  // the grid `ambient render` samples trails on, up to t_end exactly, so that the history holds
  // the very states a render of the same scene computes
  const Timeline tl = Timeline::of(job.segments.front().spec);
  const std::unique_ptr<Stepper> owned = makeStepper(job.segments.front().spec);
  Stepper& stepper = *owned;
  std::string error;
  size_t segment = 0;
  for (long k = 0;; ++k) {
    if (latest_.load() != job.generation) break;
    const double t = std::min(tl.sampleTime(k), tl.t_end);
    if (!stepper.advanceTo(t)) {
      error = "simulation failed: " + stepper.failure();
      break;
    }
    // samples before `keep` are in the history already (the run before the branch)
    if (k >= job.keep && !history_.append(job.generation, stepper.sample(), stepper.stepSize())) break;
    // the next segment's parameters from this sample on
    while (segment + 1 < job.segments.size() && job.segments[segment + 1].from == k) {
      if (stepper.continueWith(job.segments[++segment].spec)) continue;
      rhs_ += stepper.rhsEvaluations();
      history_.refuseBranch(job.generation);
      simulate(Job{{RunSegment{job.segments.back().spec, 0}}, job.generation, 0});
      return;
    }
    if (t >= tl.t_end) break;
  }
  rhs_ += stepper.rhsEvaluations();
  history_.finish(job.generation, error);
}

}  // namespace ambient::viewer
