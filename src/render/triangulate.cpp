// Ear clipping, O(n^2): fine for the few polygons (bodies, platforms) a frame holds.
#include "render/triangulate.h"

#include <cmath>

namespace ambient::render {
namespace {

double cross(const viz::Vec2& o, const viz::Vec2& a, const viz::Vec2& b) {
  return (static_cast<double>(a.x) - o.x) * (static_cast<double>(b.y) - o.y) -
         (static_cast<double>(a.y) - o.y) * (static_cast<double>(b.x) - o.x);
}

// p inside or on triangle abc (counter-clockwise)
bool inTriangle(const viz::Vec2& p, const viz::Vec2& a, const viz::Vec2& b, const viz::Vec2& c) {
  return cross(a, b, p) >= 0 && cross(b, c, p) >= 0 && cross(c, a, p) >= 0;
}

// distinct vertices in counter-clockwise order
std::vector<int> cleanRing(const std::vector<viz::Vec2>& pts) {
  std::vector<int> ring;
  for (int i = 0; i < static_cast<int>(pts.size()); ++i) {
    if (!ring.empty()) {
      const viz::Vec2& q = pts[ring.back()];
      if (q.x == pts[i].x && q.y == pts[i].y) continue;
    }
    ring.push_back(i);
  }
  while (ring.size() > 1 && pts[ring.front()].x == pts[ring.back()].x &&
         pts[ring.front()].y == pts[ring.back()].y)
    ring.pop_back();

  // shoelace area decides the winding
  double area = 0;
  for (size_t i = 0; i < ring.size(); ++i) {
    const viz::Vec2& a = pts[ring[i]];
    const viz::Vec2& b = pts[ring[(i + 1) % ring.size()]];
    area += static_cast<double>(a.x) * b.y - static_cast<double>(b.x) * a.y;
  }
  if (area < 0) std::vector<int>(ring.rbegin(), ring.rend()).swap(ring);
  return ring;
}

// a convex corner with no other vertex inside its triangle
bool isEar(const std::vector<viz::Vec2>& pts, const std::vector<int>& ring, size_t i,
           bool relaxed) {
  const size_t n = ring.size();
  const viz::Vec2& a = pts[ring[(i + n - 1) % n]];
  const viz::Vec2& b = pts[ring[i]];
  const viz::Vec2& c = pts[ring[(i + 1) % n]];
  if (cross(a, b, c) <= 0) return relaxed;
  if (relaxed) return true;
  for (size_t j = 0; j < n; ++j) {
    if (j == i || j == (i + 1) % n || j == (i + n - 1) % n) continue;
    const viz::Vec2& p = pts[ring[j]];
    // vertices coincident with a corner (touching rings) do not block the ear
    if ((p.x == a.x && p.y == a.y) || (p.x == c.x && p.y == c.y)) continue;
    if (inTriangle(p, a, b, c)) return false;
  }
  return true;
}

}  // namespace

std::vector<int> triangulate(const std::vector<viz::Vec2>& points) {
  std::vector<int> ring = cleanRing(points);
  std::vector<int> out;
  if (ring.size() < 3) return out;
  out.reserve((ring.size() - 2) * 3);

  // clip ears; collinear corners are dropped as empty ears
  while (ring.size() > 3) {
    const size_t n = ring.size();
    bool clipped = false;
    for (int pass = 0; pass < 2 && !clipped; ++pass) {
      for (size_t i = 0; i < n; ++i) {
        const viz::Vec2& a = points[ring[(i + n - 1) % n]];
        const viz::Vec2& b = points[ring[i]];
        const viz::Vec2& c = points[ring[(i + 1) % n]];
        const bool flat = cross(a, b, c) == 0;
        if (!flat && !isEar(points, ring, i, pass == 1)) continue;
        if (!flat) out.insert(out.end(), {ring[(i + n - 1) % n], ring[i], ring[(i + 1) % n]});
        ring.erase(ring.begin() + static_cast<long>(i));
        clipped = true;
        break;
      }
    }
    if (!clipped) ring.erase(ring.begin());
  }
  if (cross(points[ring[0]], points[ring[1]], points[ring[2]]) != 0)
    out.insert(out.end(), {ring[0], ring[1], ring[2]});
  return out;
}

}  // namespace ambient::render
