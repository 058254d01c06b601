#pragma once
// The parts of the built-in systems' entries (internal to study/; system.cpp registers them).
#include <memory>
#include <vector>

#include "study/figure_panels.h"
#include "study/system.h"

namespace ambient::study {

std::unique_ptr<SystemRun> makeBeanieRun(const scene::SceneSpec& spec);
std::unique_ptr<SystemRun> makeVortexRun(const scene::SceneSpec& spec);
std::unique_ptr<RunSampler> makeBeanieSampler(const scene::SceneSpec& spec);
std::unique_ptr<RunSampler> makeVortexSampler(const scene::SceneSpec& spec);
std::unique_ptr<Animation> makeBeanieAnimation(const scene::SceneSpec& spec, const Timeline& tl, int w, int h);
std::unique_ptr<Animation> makeVortexAnimation(const scene::SceneSpec& spec, const Timeline& tl, int w, int h);
PanelPlot beaniePathsPanel(const PanelContext& ctx, const std::vector<PanelRun>& runs);
PanelPlot vortexPathsPanel(const PanelContext& ctx, const std::vector<PanelRun>& runs);
PanelPlot vortexSnapshotPanel(const PanelContext& ctx);
std::vector<std::string> beanieMetricColumns(const scene::SceneSpec& spec);
std::vector<double> evaluateBeanieMetric(const scene::SceneSpec& spec);

}  // namespace ambient::study
