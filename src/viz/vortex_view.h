#pragma once
// Drawing the cylinder among point vortices: normalized flow arrows, optional streamlines,
// vortex trails, vortices coloured by sign (red counter-clockwise, blue clockwise) and sized by
// |κ|, the body with a heading mark, its path with start (green) and current (red) markers.
// The picture at t is built from the run's history (the animation owns it): the trails and the
// path are the samples before t.
#include <string>
#include <vector>

#include "scene/scene_spec.h"
#include "sim/vortex_system.h"
#include "viz/camera.h"
#include "viz/frame.h"
#include "viz/history.h"

namespace ambient::viz {

// the region a run visits, from a cheap pre-pass
struct VortexExtents {
  Extent body;      // body centres
  void add(const sim::VortexState& s);
};

// one instant of a vortex run
struct VortexSample {
  double t = 0;  // s
  sim::VortexState state;
};
using VortexHistory = History<VortexSample>;

class VortexView {
 public:
  // the view options, the ejection (its target is drawn), the overlay's title and the
  // line/text scale relative to a 1080p frame
  VortexView(const scene::ViewSpec& view, const sim::EjectionSpec& ejection, std::string title,
             double scale, int width, int height);

  void setExtents(const VortexExtents& extents);
  // the whole picture at time t (which `history` must hold a sample at): one panel filling the
  // frame, colour bar and overlay
  Frame build(const VortexHistory& history, double t) const;
  // one panel of the picture into `viewport` (px) of a larger figure, with a camera rect
  void drawPanel(Panel& p, const VortexHistory& history, double t) const;
  WorldRect camera(const sim::VortexState& s, double aspect) const;
  // line widths and marker sizes in px per point (default: from the frame height)
  void setPointScale(float px_per_pt) { pt_ = px_per_pt; }
  // the speed range of the last arrow field drawn (for a colour bar)
  std::pair<double, double> speedRange() const { return speed_range_; }

 private:
  bool layer(scene::Layer l) const;
  void drawFlow(Panel& p, const sim::VortexState& s) const;
  void drawTrails(Panel& p, const VortexHistory& h, size_t last) const;
  void drawVortices(Panel& p, const sim::VortexState& s) const;
  void drawBody(Panel& p, const sim::VortexState& s) const;
  void drawPath(Panel& p, const VortexHistory& h, size_t last, const sim::VortexState& s) const;
  void drawTarget(Panel& p, const sim::VortexState& s) const;
  Vec2 toView(double x, double y, const sim::VortexState& s) const;

  scene::ViewSpec view_;
  sim::EjectionSpec ejection_;
  std::string title_;
  int width_, height_;
  float pt_;
  bool body_frame_;
  VortexExtents extents_;
  mutable std::pair<double, double> speed_range_{0, 0};
};

}  // namespace ambient::viz
