// Outlines and grids in world coordinates.
#include "viz/shapes.h"

#include <cmath>

namespace ambient::viz {

Vec2 Pose2::apply(double bx, double by) const {
  const double c = std::cos(theta), s = std::sin(theta);
  return {static_cast<float>(x + c * bx - s * by), static_cast<float>(y + s * bx + c * by)};
}

std::vector<Vec2> place(const Pose2& pose, const std::vector<Vec2>& body_points) {
  std::vector<Vec2> out;
  out.reserve(body_points.size());
  for (const Vec2& p : body_points) out.push_back(pose.apply(p.x, p.y));
  return out;
}

std::vector<Vec2> circlePoints(double cx, double cy, double r, int n) {
  std::vector<Vec2> out;
  out.reserve(n);
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    out.push_back({static_cast<float>(cx + r * std::cos(a)), static_cast<float>(cy + r * std::sin(a))});
  }
  return out;
}

std::vector<Vec2> eggOutline(double back, double front, double w, int n) {
  // an ellipse whose rear half is fuller than its front: the heading reads at a glance
  const double cx = 0.5 * (front - back), rx = 0.5 * (front + back);
  std::vector<Vec2> out;
  out.reserve(n);
  for (int i = 0; i < n; ++i) {
    const double s = 2 * M_PI * i / n;
    const double taper = 1.0 - 0.22 * std::cos(s);  // narrower towards +x
    out.push_back({static_cast<float>(cx + rx * std::cos(s)),
                   static_cast<float>(w * taper * std::sin(s))});
  }
  return out;
}

std::vector<Vec2> rectOutline(double l, double w) {
  const float hl = static_cast<float>(l / 2), hw = static_cast<float>(w / 2);
  return {{-hl, -hw}, {hl, -hw}, {hl, hw}, {-hl, hw}};
}

double niceStep(double span, double count) {
  const double raw = span / count;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * mag;
}

void addGrid(std::vector<Item>& items, const WorldRect& r, double step, double ox, double oy,
             Color color, float width_px, int skip_every) {
  // line k sits at origin + k·step; every skip_every-th one is left to a coarser grid on top
  auto skipped = [&](double pos, double origin) {
    if (skip_every <= 0) return false;
    const long k = std::lround((pos - origin) / step);
    return k % skip_every == 0;
  };
  // vertical then horizontal lines inside [xmin, xmax] × [ymin, ymax]
  for (double x = ox + std::ceil((r.xmin - ox) / step) * step; x <= r.xmax; x += step) {
    if (skipped(x, ox)) continue;
    Polyline l;
    l.points = {{float(x), float(r.ymin)}, {float(x), float(r.ymax)}};
    l.color = color;
    l.width_px = width_px;
    items.emplace_back(std::move(l));
  }
  for (double y = oy + std::ceil((r.ymin - oy) / step) * step; y <= r.ymax; y += step) {
    if (skipped(y, oy)) continue;
    Polyline l;
    l.points = {{float(r.xmin), float(y)}, {float(r.xmax), float(y)}};
    l.color = color;
    l.width_px = width_px;
    items.emplace_back(std::move(l));
  }
}

}  // namespace ambient::viz
