#pragma once
// Geometry helpers for builders: placing body-frame outlines in the world, circles, grids.
#include <vector>

#include "viz/frame.h"

namespace ambient::viz {

// a rigid placement: rotate by theta (rad) then translate
struct Pose2 {
  double x = 0, y = 0, theta = 0;
  Vec2 apply(double bx, double by) const;
};

// points of a closed outline, body frame -> world
std::vector<Vec2> place(const Pose2& pose, const std::vector<Vec2>& body_points);

// n points on a circle (closed polyline without the repeated first point)
std::vector<Vec2> circlePoints(double cx, double cy, double r, int n);

// a rounded egg outline along +x, from x = -back to x = +front, half-width w (body frame)
std::vector<Vec2> eggOutline(double back, double front, double w, int n);

// a rectangle centred at the origin along +x (body frame), length l and width w
std::vector<Vec2> rectOutline(double l, double w);

// a "nice" grid step (1, 2 or 5 × 10^k) giving about `count` steps across `span`
double niceStep(double span, double count);

// grid lines every `step` inside the rectangle, offset by (ox, oy), one polyline per line;
// with skip_every = n > 0, every n-th line (those at ox + k·n·step) is left out, for a grid
// n times coarser drawn on top of it
void addGrid(std::vector<Item>& items, const WorldRect& rect, double step, double ox, double oy,
             Color color, float width_px, int skip_every = 0);

}  // namespace ambient::viz
