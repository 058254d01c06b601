#pragma once
// The parts of the built-in systems' entries (internal to study/; system.cpp registers them).
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "study/figure_panels.h"
#include "study/parameters.h"
#include "study/system.h"

namespace ambient::study {

std::unique_ptr<SystemRun> makeBeanieRun(const scene::SceneSpec& spec);
std::unique_ptr<SystemRun> makeVortexRun(const scene::SceneSpec& spec);
std::unique_ptr<RunSampler> makeBeanieSampler(const scene::SceneSpec& spec);
std::unique_ptr<RunSampler> makeVortexSampler(const scene::SceneSpec& spec);
std::unique_ptr<Animation> makeBeanieAnimation(const scene::SceneSpec& spec, const Timeline& tl, int w, int h);
std::unique_ptr<Animation> makeVortexAnimation(const scene::SceneSpec& spec, const Timeline& tl, int w, int h);
std::unique_ptr<SteppedRun> makeBeanieSteppedRun(const scene::SceneSpec& spec);
std::unique_ptr<SteppedRun> makeVortexSteppedRun(const scene::SceneSpec& spec);
std::unique_ptr<SamplePictures> makeBeaniePictures(const scene::SceneSpec& spec, int w, int h);
std::unique_ptr<SamplePictures> makeVortexPictures(const scene::SceneSpec& spec, int w, int h);
void beanieParameters(const scene::SceneSpec& spec, std::vector<Parameter>& out);
void vortexParameters(const scene::SceneSpec& spec, std::vector<Parameter>& out);
std::vector<Choice> beanieChoices(const scene::SceneSpec& spec);
std::vector<std::pair<std::string, std::string>> beanieStartKeys();
std::vector<std::pair<std::string, std::string>> vortexStartKeys();
Perturbing beaniePerturbing();
Perturbing vortexPerturbing();
PanelPlot beaniePathsPanel(const PanelContext& ctx, const std::vector<PanelRun>& runs);
PanelPlot vortexPathsPanel(const PanelContext& ctx, const std::vector<PanelRun>& runs);
PanelPlot vortexSnapshotPanel(const PanelContext& ctx);
std::vector<std::string> beanieMetricColumns(const scene::SceneSpec& spec);
std::vector<double> evaluateBeanieMetric(const scene::SceneSpec& spec);

}  // namespace ambient::study
