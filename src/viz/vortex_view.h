#pragma once
// Drawing the cylinder among point vortices: normalized flow arrows, optional streamlines,
// vortex trails, vortices coloured by sign (red counter-clockwise, blue clockwise) and sized by
// |κ|, the body with a heading mark, its path with start (green) and current (red) markers.
#include <string>
#include <vector>

#include "scene/scene_spec.h"
#include "sim/vortex_system.h"
#include "viz/camera.h"
#include "viz/frame.h"

namespace ambient::viz {

// the region a run visits, from a cheap pre-pass
struct VortexExtents {
  Extent body;      // body centres
  void add(const sim::VortexState& s);
};

class VortexView {
 public:
  // the view options, the ejection (its target is drawn), the overlay's title and the
  // line/text scale relative to a 1080p frame
  VortexView(const scene::ViewSpec& view, const sim::EjectionSpec& ejection, std::string title,
             double scale, int width, int height);

  void setExtents(const VortexExtents& extents);
  // appends the body and vortex positions at time t to the trails (in time order)
  void record(double t, const sim::VortexState& s);
  // the whole picture at time t: one panel filling the frame, colour bar and overlay
  Frame build(double t, const sim::VortexState& s) const;
  // one panel of the picture into `viewport` (px) of a larger figure, with a camera rect
  void drawPanel(Panel& p, double t, const sim::VortexState& s) const;
  WorldRect camera(const sim::VortexState& s, double aspect) const;
  // line widths and marker sizes in px per point (default: from the frame height)
  void setPointScale(float px_per_pt) { pt_ = px_per_pt; }
  // the speed range of the last arrow field drawn (for a colour bar)
  std::pair<double, double> speedRange() const { return speed_range_; }

 private:
  bool layer(scene::Layer l) const;
  void drawFlow(Panel& p, const sim::VortexState& s) const;
  void drawTrails(Panel& p) const;
  void drawVortices(Panel& p, const sim::VortexState& s) const;
  void drawBody(Panel& p, const sim::VortexState& s) const;
  void drawPath(Panel& p, const sim::VortexState& s) const;
  void drawTarget(Panel& p, const sim::VortexState& s) const;
  Vec2 toView(double x, double y, const sim::VortexState& s) const;

  scene::ViewSpec view_;
  sim::EjectionSpec ejection_;
  std::string title_;
  int width_, height_;
  float pt_;
  bool body_frame_;
  VortexExtents extents_;
  std::vector<Vec2> body_path_;                 // world
  std::vector<std::vector<Vec2>> vortex_paths_; // per vortex, world
  std::vector<bool> vortex_positive_;           // sign of each vortex's κ, for trail colours
  mutable std::pair<double, double> speed_range_{0, 0};
};

}  // namespace ambient::viz
