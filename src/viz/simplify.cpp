// Sleeve-fit simplification of strokes: see simplify.h.
#include "viz/simplify.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace ambient::viz {
namespace {

// the run of points from one kept point: the directions (radians, relative to the first
// point's) a segment from it may take, and how far the farthest point so far lies
struct Sleeve {
  viz::Vec2 anchor;
  float base = 0;
  float lo = -std::numeric_limits<float>::infinity();
  float hi = std::numeric_limits<float>::infinity();
  float reach = 0;   // px
  bool started = false;
};

float angleTo(const Sleeve& s, float dx, float dy) {
  float theta = std::atan2(dy, dx) - s.base;
  if (theta > std::numbers::pi_v<float>) theta -= 2 * std::numbers::pi_v<float>;
  if (theta < -std::numbers::pi_v<float>) theta += 2 * std::numbers::pi_v<float>;
  return theta;
}

}  // namespace

void keepVisiblePoints(const std::vector<viz::Vec2>& points, float tolerance, std::vector<int>& kept) {
  kept.clear();
  const int n = static_cast<int>(points.size());
  if (n == 0) return;
  kept.push_back(0);
  Sleeve s{points[0]};
  for (int k = 1; k < n; ++k) {
    const float dx = points[k].x - s.anchor.x, dy = points[k].y - s.anchor.y;
    const float r = std::hypot(dx, dy);
    if (r <= tolerance) continue;  // on the anchor: constrains nothing, and dropping it is safe
    if (!s.started) {
      s.base = std::atan2(dy, dx);
      s.started = true;
    }
    // k can end the segment if its direction fits every point since the anchor and it lies
    // beyond all of them; otherwise the point before it is kept and starts a new run
    const float theta = angleTo(s, dx, dy);
    if (theta < s.lo || theta > s.hi || r < s.reach) {
      kept.push_back(k - 1);
      s = Sleeve{points[k - 1]};
      --k;  // k again, from the new anchor
      continue;
    }
    // k stays within `tolerance` of segments whose direction is within asin(tol / r) of its own
    const float half = std::asin(tolerance / r);
    s.lo = std::max(s.lo, theta - half);
    s.hi = std::min(s.hi, theta + half);
    s.reach = r;
  }
  if (kept.back() != n - 1) kept.push_back(n - 1);
}

}  // namespace ambient::viz
