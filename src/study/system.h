#pragma once
// The system interface: one registration per physical system. An entry says how scene/ reads
// it (scene/system_sections.h) and how the study layer runs, samples, animates, plots and
// measures it; nothing else in the program branches on the system. beanie and vortex are
// registered here; another system (a test's, a new model) calls registerSystem once before
// loading its scenes.
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "scene/scene_spec.h"
#include "scene/system_sections.h"
#include "study/animation.h"
#include "study/parameters.h"
#include "study/perturb.h"
#include "study/run_sampler.h"
#include "study/stepped_run.h"
#include "study/timeline.h"

namespace ambient::study {

struct PanelContext;
struct PanelPlot;
struct PanelRun;

// a simulation of any system, advanced by dense output (exact times, whatever the stops)
class SystemRun {
 public:
  virtual ~SystemRun() = default;
  virtual bool advanceTo(double t) = 0;   // false on failure; failure() says when and why
  virtual std::string failure() const = 0;
  virtual long rhsEvaluations() const = 0;
};

struct SystemEntry {
  scene::SystemSections sections;   // name, sections, layers, defaults
  std::function<std::unique_ptr<SystemRun>(const scene::SceneSpec&)> run;
  // the CSV columns of `ambient simulate`, and what figure time series plot
  std::function<std::unique_ptr<RunSampler>(const scene::SceneSpec&)> sampler;
  std::function<std::unique_ptr<Animation>(const scene::SceneSpec&, const Timeline&, int width,
                                           int height)> animation;
  // what an interactive front-end steps and draws (stepped_run.h); empty: made of the sampler
  // (rows, no state) and the animation (a frame at each sample's time)
  std::function<std::unique_ptr<SteppedRun>(const scene::SceneSpec&)> stepped;
  std::function<std::unique_ptr<SamplePictures>(const scene::SceneSpec&, int width, int height)> pictures;
  // what an interactive front-end lists to edit (parameters.h; empty: only [simulate] t_end),
  // and the column its live plot shows first ("": the first after t)
  std::function<void(const scene::SceneSpec&, std::vector<Parameter>&)> parameters;
  std::function<std::vector<Choice>(const scene::SceneSpec&)> choices;
  std::string plot_column;
  // the (section, key) of the keys that only set the state at t = 0 (setsInitialState)
  std::vector<std::pair<std::string, std::string>> start_keys;
  // how a front-end's pointer perturbs it as [[event]]s (perturb.h)
  Perturbing perturb;
  // optional (empty: the panel kind or the metric is refused for this system)
  std::function<PanelPlot(const PanelContext&, const std::vector<PanelRun>&)> paths_panel;
  std::function<PanelPlot(const PanelContext&)> snapshot_panel;
  std::function<std::vector<std::string>(const scene::SceneSpec&)> metric_columns;
  std::function<std::vector<double>(const scene::SceneSpec&)> metric;
};

// Adds (or replaces) a system, its scene part included. A replacement is a new entry: a
// reference systemOf handed out before it still reads the old, whole entry.
void registerSystem(SystemEntry entry);
// The entry of spec.system. Throws UsageError for a name nobody registered.
const SystemEntry& systemOf(const scene::SceneSpec& spec);

// a run's progress to t, or SimulationError naming the scene, the time and why
void advanceOrThrow(SystemRun& run, double t, const std::string& scene_path);

}  // namespace ambient::study
