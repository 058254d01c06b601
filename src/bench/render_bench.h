#pragma once
// A synthetic frame of the size design.md budgets for, and a timing loop over it.
#include "viz/frame.h"

namespace ambient::render {

// ~3000 polyline segments (trails, some translucent), 50 discs, a few polygons, 2000 arrows,
// axis labels and an overlay, deterministic for a given size.
viz::Frame benchmarkFrame(int width, int height);

// Draws benchmarkFrame `frames` times (after one warm-up draw) with `msaa` samples, prints
// one line with draw, read back and total ms per frame to stdout, and returns the total.
double benchmarkScene(int width, int height, int frames, int msaa = 0);

}  // namespace ambient::render
