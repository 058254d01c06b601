#pragma once
// The parts of the vortex system's registration (internal to systems/vortex/;
// vortex_register.cpp puts them into its entry).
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
// [body], [[vortex]], [ejection], [neighbour], its [view] follow subject and its [[event]]
// kinds with their cap (vortex_sections.cpp)
void readVortexSystem(Section& top, SceneSpec& spec);
std::optional<FollowSpec> readVortexFollow(Section& s, const std::string& name, const SceneSpec& spec);
std::vector<EventKind> vortexEvents();
void checkVortexEvents(Section& top, const SceneSpec& spec);
}  // namespace ambient::scene

namespace ambient::study {
std::unique_ptr<RunSampler> makeVortexSampler(const scene::SceneSpec& spec);
void vortexParameters(const scene::SceneSpec& spec, std::vector<Parameter>& out);
std::vector<std::pair<std::string, std::string>> vortexStartKeys();
Perturbing vortexPerturbing();
PanelPlot vortexPathsPanel(const PanelContext& ctx, const std::vector<PanelRun>& runs);
PanelPlot vortexSnapshotPanel(const PanelContext& ctx);
// [sweep] metric = "mean_forward_speed": u_mean = (x_c(t_end) − x_c(0)) / t_end, m/s, the
// cylinder's mean speed along +x over the whole run (T = t_end, s)
std::vector<std::string> vortexMetricColumns();
std::vector<double> evaluateVortexMetric(const scene::SceneSpec& spec);
}  // namespace ambient::study
