#pragma once
// `ambient simulate --csv`: the run's table (see run_sampler.h for the columns), and for vortex
// scenes t, k, x, y, kappa per vortex and sample, and the t, gamma, alpha of each ejection.
#include <string>

#include "scene/scene_spec.h"

namespace ambient::study {

void writeTables(const scene::SceneSpec& spec, double every, const std::string& path,
                 const std::string& vortices_path, const std::string& ejections_path);

}  // namespace ambient::study
