// The Chaplygin sleigh's one registration (docs/adding-a-system.md walks through it).
#include "study/system.h"
#include "systems/sleigh/sleigh_parts.h"
#include "systems/systems.h"

namespace ambient::systems {

void registerSleigh() {
  study::SystemEntry e;
  scene::SystemSections& s = e.sections;
  s.name = "sleigh";
  s.layers = {"track", "body"};
  s.events = sleigh::sleighEvents();
  s.sweep_metrics = {"mean_forward_speed"};
  s.read = sleigh::readSleigh;
  s.keys = sleigh::sleighKeys();
  e.run = [](const scene::SceneSpec& spec) -> std::unique_ptr<study::SystemRun> {
    // the sampler's run behind the system interface
    struct Run : study::SystemRun {
      explicit Run(const sleigh::SleighSpec& p) : run(p) {}
      bool advanceTo(double t) override { return run.advanceTo(t); }
      std::string failure() const override { return run.failure(); }
      long rhsEvaluations() const override { return run.rhsEvaluations(); }
      sleigh::SleighRun run;
    };
    return std::make_unique<Run>(spec.modelAs<sleigh::SleighSpec>());
  };
  e.sampler = sleigh::makeSleighSampler;
  e.animation = sleigh::makeSleighAnimation;
  e.plot_column = "v";
  e.start_keys = {{"sleigh", "v0"}, {"sleigh", "omega0"}, {"sleigh", "theta0"}};
  e.metric_columns = [](const scene::SceneSpec&) { return std::vector<std::string>{"v_mean", "T"}; };
  e.metric = sleigh::sleighMeanForwardSpeed;
  study::registerSystem(std::move(e));
}

}  // namespace ambient::systems
