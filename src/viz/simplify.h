#pragma once
// Dropping the points of a stroke that no one could see go: a trail sampled for the
// integrator has hundreds of points a few pixels apart along nearly straight runs, and
// llvmpipe pays for each capsule (its vertices, its triangles, the overlap at each joint).
#include <vector>

#include "viz/frame.h"

namespace ambient::viz {

// Indices of the points of the open polyline `points` (px) to keep: the first, the last, and
// enough between that every dropped point lies within `tolerance` px of the kept segment
// that replaces it, and beside it, not past either end. One pass (a sleeve fit: the
// directions from the last kept point that stay within `tolerance` of every point since
// narrow until the next point falls outside them).
void keepVisiblePoints(const std::vector<viz::Vec2>& points, float tolerance, std::vector<int>& kept);

}  // namespace ambient::viz
