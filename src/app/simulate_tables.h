#pragma once
// Per-sample CSV tables of a run (ambient simulate --csv).
#include <string>

#include "scene/scene_spec.h"

namespace ambient::app {

// t, xp, yp, per beanie i: x{i}, y{i}, theta{i}, phi{i}, xi{i}, J_LT{i}, J_RW{i}, then J_X, J_Y,
// energy, constraint_residual; one row every `every` s from 0 to t_end.
void writeBeanieTable(const scene::SceneSpec& spec, double every, const std::string& path);

// t, xc, yc, u, v, n_vortices, energy, Lx, Ly, min_gap; optionally t, k, x, y, kappa rows
// and the t, gamma, alpha of each ejection.
void writeVortexTables(const scene::SceneSpec& spec, double every, const std::string& path,
                       const std::string& vortices_path, const std::string& ejections_path);

}  // namespace ambient::app
