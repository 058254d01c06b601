#pragma once
// Ear-clipping triangulation of simple polygons (no GL; used for polygon fills).
#include <vector>

#include "viz/frame.h"

namespace ambient::render {

// Triangulates a simple polygon given in either winding (a repeated closing point and
// consecutive duplicates are ignored). Returns vertex indices into `points`, three per
// triangle; fewer than three distinct points give none. A self-intersecting input still
// yields triangles (the ear test is relaxed when no proper ear remains), not an error.
std::vector<int> triangulate(const std::vector<viz::Vec2>& points);

}  // namespace ambient::render
