#pragma once
// The sweep animation (`ambient render SCENE --sweep`): the scene's [sweep] values in order,
// each for [render] sweep_seconds of video. The left half shows that value's run (the scene's
// animation over [0, simulate.t_end], camera as [view] says) captioned "ω = 1.23"; the right
// half shows the response curve growing, one point per value, the current one highlighted by a
// larger red marker, on axes fixed over the whole sweep from the first frame, with the
// ω_nat/ω_mod marks and band when the parameter is platform.omega. Every metric value is
// computed first; frames are then built on the fly (one run in memory at a time).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "study/animation.h"
#include "study/timeline.h"
#include "scene/load_scene.h"
#include "viz/frame.h"
#include "viz/plot.h"

namespace ambient::study {

// The response curve's panel: the first [figure] sweep panel, else one plotting the metric's
// natural column; a drive-frequency sweep always marks ω_nat and ω_mod (and the band).
scene::PanelSpec sweepCurvePanel(const scene::SceneSpec& spec);
// The response curve of spec's [sweep] on `panel` (sweepCurvePanel's): the metric of the first
// results.size() values (evaluateMetric rows), as sweep figures draw it.
viz::Plot sweepCurvePlot(const scene::SceneSpec& spec, const scene::PanelSpec& panel,
                         const std::vector<std::vector<double>>& results);
// the curve's x of a sweep value (for x = "M/m", the value over beanie 1's m)
double sweepCurveX(const scene::SceneSpec& spec, const scene::PanelSpec& panel, double value);

class SweepAnimation {
 public:
  // Builds every value's scene from `doc` with `sets` then "<parameter>=<value>" (a bad value is
  // reported at the [sweep] entry: SceneError), drawing at spec.render's size, and evaluates the
  // metric of every value in parallel (`on_progress(done, total)` after each, serialized; may
  // be empty). The curve's axes
  // follow the first sweep panel of a [figure] if there is one. Throws UsageError when `spec`
  // has no [sweep], SimulationError when a run fails.
  SweepAnimation(const scene::SceneDocument& doc, const std::vector<std::string>& sets,
                 const scene::SceneSpec& spec,
                 const std::function<void(long, long)>& on_progress);
  ~SweepAnimation();

  // Frames per value: max(2, round(sweep_seconds · fps)), the first at t = 0 and the last at
  // t_end of that run; frames() is that times the number of values.
  int framesPerValue() const { return per_value_; }
  int frames() const { return per_value_ * static_cast<int>(points_.size()); }

  // Frame i in [0, frames()), i non-decreasing across calls (a jump ahead skips the values in
  // between without simulating them). Throws SimulationError naming the time.
  viz::Frame frameAt(int i);

 private:
  void startValue(int k);
  void addCurve(viz::Frame& f, int k) const;
  void addCaption(viz::Frame& f, int k) const;

  scene::SceneSpec base_;
  std::vector<scene::SceneSpec> points_;
  std::vector<std::vector<double>> results_;
  scene::PanelSpec panel_;                 // axes, x, y and marks of the curve
  viz::Plot full_;                         // the whole curve, invisible: fixes axes and legend
  int per_value_ = 2;
  int left_w_ = 0;                         // px: width of the run's half
  float plot_pt_ = 1;                      // px per point of the curve's text and lines
  int current_ = -1;                       // value whose run is loaded
  Timeline timeline_;
  std::unique_ptr<Animation> anim_;
};

}  // namespace ambient::study
