#pragma once
// The [sweep] metric of one scene point: its CSV columns and values. Shared by
// `ambient sweep` (every point) and `ambient simulate --metric` (one point).
#include <string>
#include <vector>

#include "scene/load_scene.h"
#include "scene/scene_spec.h"

namespace ambient::study {

std::vector<std::string> metricColumns(const scene::SceneSpec& spec);
// The scene at one sweep value: `sets` then parameter=value. A bad parameter key is reported
// at the [sweep] entry of the file, not as a --set option.
scene::SceneSpec sweepPointSpec(const scene::SceneDocument& doc, std::vector<std::string> sets,
                                const scene::SweepSpec& sweep, double value);

// Runs the point. Throws SimulationError naming the scene and the failure.
std::vector<double> evaluateMetric(const scene::SceneSpec& spec);

}  // namespace ambient::study
