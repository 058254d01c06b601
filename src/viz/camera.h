#pragma once
// 2D cameras: which world rectangle a panel shows. "fit" frames everything a whole run visits
// (fixed, so a video's background stays still and encodes cheaply); "follow" keeps a tracked
// point centred with a constant zoom; "fixed" is a centre and a span from the scene.
#include <limits>

#include "viz/frame.h"

namespace ambient::viz {

// axis-aligned bounding box that grows as points are added
struct Extent {
  double xmin = std::numeric_limits<double>::infinity();
  double xmax = -std::numeric_limits<double>::infinity();
  double ymin = std::numeric_limits<double>::infinity();
  double ymax = -std::numeric_limits<double>::infinity();

  void add(double x, double y, double pad = 0);
  void add(const Extent& e);
  bool valid() const { return xmin <= xmax && ymin <= ymax; }
  double width() const { return xmax - xmin; }
  double height() const { return ymax - ymin; }
};

// the smallest rectangle of aspect `aspect` (width/height) containing `e` plus a margin of
// `margin` × its size on every side, with at least `min_span` world units vertically
WorldRect fitRect(const Extent& e, double aspect, double margin, double min_span);

// a rectangle of height `span` centred on (cx, cy)
WorldRect centredRect(double cx, double cy, double span, double aspect);

}  // namespace ambient::viz
