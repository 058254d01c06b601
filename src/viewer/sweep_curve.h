#pragma once
// SweepCurve: the response curve of a scene's [sweep] (the metric `ambient sweep` writes, one
// point per value) computed on a thread of its own, value by value in the sweep's order, so
// the Sweep panel can draw the curve as it grows while the UI stays responsive. start() with
// other overrides cancels the job at once (the point in progress is finished and dropped) and
// begins the new one: the latest edit wins.
#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "scene/load_scene.h"
#include "viewer/latest_job.h"

namespace ambient::viewer {

struct SweepProgress {
  long job = 0;           // counts start() calls that began a job
  long done = 0;          // values evaluated (the first `done` of the sweep)
  long total = 0;         // values in the sweep
  bool running = false;
  bool canceled = false;  // cancel() stopped it before the end
  std::string error;      // why it stopped ("" = it did not)
};

class SweepCurve {
 public:
  SweepCurve();
  ~SweepCurve();  // cancels and joins
  SweepCurve(const SweepCurve&) = delete;
  SweepCurve& operator=(const SweepCurve&) = delete;

  // Evaluates spec.sweep's metric at every value of the scene `doc` with `sets` then
  // parameter=value, unless the current (or finished) job has the same document and sets.
  // Returns whether a new job began.
  bool start(std::shared_ptr<const scene::SceneDocument> doc, const std::vector<std::string>& sets,
             const scene::SweepSpec& sweep);
  // Stops the current job after the point in progress; the points done stay.
  void cancel();

  SweepProgress progress() const;
  // the metric rows of the values done so far (evaluateMetric's columns), in sweep order
  std::vector<std::vector<double>> results() const;
  const std::vector<std::string>& sets() const { return sets_; }

 private:
  struct Job {
    std::shared_ptr<const scene::SceneDocument> doc;
    std::vector<std::string> sets;
    scene::SweepSpec sweep;
    long id = 0;
  };
  void run(const Job& job);

  // the job's identity, on the UI thread only
  std::shared_ptr<const scene::SceneDocument> doc_;
  std::vector<std::string> sets_;
  bool started_ = false;

  mutable std::mutex mutex_;  // guards progress_ and results_
  std::atomic<long> latest_{0};  // id of the job that may run; anything else stops
  SweepProgress progress_;
  std::vector<std::vector<double>> results_;
  std::unique_ptr<LatestJobThread<Job>> thread_;  // last: its job reads the rest
};

}  // namespace ambient::viewer
