#pragma once
// The [sweep] metric of one scene point: its CSV columns and values. Shared by
// `ambient sweep` (every point) and `ambient simulate --metric` (one point).
#include <string>
#include <vector>

#include "scene/scene_spec.h"

namespace ambient::app {

std::vector<std::string> metricColumns(const scene::SceneSpec& spec);
// Runs the point. Throws SimulationError naming the scene and the failure.
std::vector<double> evaluateMetric(const scene::SceneSpec& spec);

}  // namespace ambient::app
