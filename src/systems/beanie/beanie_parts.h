#pragma once
// The parts of the beanie system's registration (internal to systems/beanie/;
// beanie_register.cpp puts them into its entry).
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scene/system_sections.h"
#include "study/figure_panels.h"
#include "study/parameters.h"
#include "study/perturb.h"
#include "study/run_sampler.h"

namespace ambient::scene {
// [platform], [[beanie]], its [view] follow subjects and its [[event]] kinds (beanie_sections.cpp)
void readBeanieSystem(Section& top, SceneSpec& spec);
std::optional<FollowSpec> readBeanieFollow(Section& s, const std::string& name, const SceneSpec& spec);
std::vector<EventKind> beanieEvents();
}  // namespace ambient::scene

namespace ambient::study {
std::unique_ptr<RunSampler> makeBeanieSampler(const scene::SceneSpec& spec);
void beanieParameters(const scene::SceneSpec& spec, std::vector<Parameter>& out);
std::vector<Choice> beanieChoices(const scene::SceneSpec& spec);
std::vector<std::pair<std::string, std::string>> beanieStartKeys();
Perturbing beaniePerturbing();
PanelPlot beaniePathsPanel(const PanelContext& ctx, const std::vector<PanelRun>& runs);
std::vector<std::string> beanieMetricColumns(const scene::SceneSpec& spec);
std::vector<double> evaluateBeanieMetric(const scene::SceneSpec& spec);
}  // namespace ambient::study
