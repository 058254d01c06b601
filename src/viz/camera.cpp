// Camera rectangles for panels.
#include "viz/camera.h"

#include <algorithm>

namespace ambient::viz {

void Extent::add(double x, double y, double pad) {
  xmin = std::min(xmin, x - pad);
  xmax = std::max(xmax, x + pad);
  ymin = std::min(ymin, y - pad);
  ymax = std::max(ymax, y + pad);
}

void Extent::add(const Extent& e) {
  if (!e.valid()) return;
  add(e.xmin, e.ymin);
  add(e.xmax, e.ymax);
}

WorldRect centredRect(double cx, double cy, double span, double aspect) {
  const double hw = 0.5 * span * aspect, hh = 0.5 * span;
  return {cx - hw, cx + hw, cy - hh, cy + hh};
}

WorldRect fitRect(const Extent& e, double aspect, double margin, double min_span) {
  if (!e.valid()) return centredRect(0, 0, min_span, aspect);
  // grow the box by the margin, then widen the short side to the panel's aspect
  const double cx = 0.5 * (e.xmin + e.xmax), cy = 0.5 * (e.ymin + e.ymax);
  const double w = e.width() * (1 + 2 * margin), h = e.height() * (1 + 2 * margin);
  const double span = std::max({h, w / aspect, min_span});
  return centredRect(cx, cy, span, aspect);
}

}  // namespace ambient::viz
