#pragma once
// The parts of the sleigh's registration (internal to systems/sleigh/).
#include <memory>
#include <vector>

#include "scene/scene_keys.h"
#include "scene/system_sections.h"
#include "study/animation.h"
#include "study/run_sampler.h"
#include "study/timeline.h"
#include "systems/sleigh/sleigh_model.h"

namespace ambient::sleigh {

std::vector<scene::KeyInfo> sleighKeys();
void readSleigh(scene::Section& top, scene::SceneSpec& spec);
std::vector<scene::EventKind> sleighEvents();
// columns t, x, y, theta, v, omega, energy
std::unique_ptr<study::RunSampler> makeSleighSampler(const scene::SceneSpec& spec);
// the layers "track" (the knife edge's path so far) and "body" (body and runner)
std::unique_ptr<study::Animation> makeSleighAnimation(const scene::SceneSpec& spec, const study::Timeline& tl,
                                                      int width, int height);
// [sweep] metric = "mean_forward_speed": the mean of v over [0, t_end] (m/s), and t_end (s)
std::vector<double> sleighMeanForwardSpeed(const scene::SceneSpec& spec);

}  // namespace ambient::sleigh
