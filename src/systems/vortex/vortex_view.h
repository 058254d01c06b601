#pragma once
// Drawing the cylinder among point vortices: normalized flow arrows, optional streamlines,
// vortex trails, vortices coloured by sign (red counter-clockwise, blue clockwise) and sized by
// |κ|, the body with a heading mark, its path with start (white, ringed) and current (ink) markers.
// The picture at t is built from the run's history (the animation owns it): the trails and the
// path are the samples before t.
#include <string>
#include <vector>

#include "scene/scene_spec.h"
#include "sim/vortex_system.h"
#include "viz/camera.h"
#include "viz/camera_track.h"
#include "viz/frame.h"
#include "viz/history.h"

namespace ambient::viz {

// where the cylinder and the vortices near it are at one sample
struct VortexPlaces {
  double t = 0;        // s
  double cx = 0, cy = 0, radius = 1;  // the cylinder, world
  Extent near;         // the vortices within kNearRadii radii of its centre, world
};
inline constexpr double kNearRadii = 5;

// the region a run visits and the places at each sample, from a cheap pre-pass
struct VortexExtents {
  Extent body;      // body centres
  std::vector<VortexPlaces> places;  // in time order
  void add(double t, const sim::VortexState& s);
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
  // the camera at time t (state s at t) for a panel of `aspect` (width / height)
  WorldRect camera(double t, const sim::VortexState& s, double aspect) const;
  // line widths and marker sizes in px per point (default: from the frame height)
  void setPointScale(float px_per_pt) { pt_ = px_per_pt; }
  // the speed range of the last arrow field drawn (for a colour bar)
  std::pair<double, double> speedRange() const { return speed_range_; }

 private:
  bool layer(const std::string& name) const;
  void drawFlow(Panel& p, const sim::VortexState& s) const;
  void drawTrails(Panel& p, const VortexHistory& h, size_t last) const;
  void drawVortices(Panel& p, const sim::VortexState& s) const;
  void drawBody(Panel& p, const sim::VortexState& s) const;
  void drawPath(Panel& p, const VortexHistory& h, size_t last, const sim::VortexState& s) const;
  void drawTarget(Panel& p, const sim::VortexState& s) const;
  Vec2 toView(double x, double y, const sim::VortexState& s) const;
  Extent subject(const VortexPlaces& at) const;  // what group and follow keep in view

  scene::ViewSpec view_;
  sim::EjectionSpec ejection_;
  std::string title_;
  int width_, height_;
  float pt_;
  bool body_frame_;
  VortexExtents extents_;
  CameraTrack track_;      // the subject over extents_.places, smoothed
  size_t tracked_ = 0;     // extents_.places [0, tracked_) are in track_
  mutable std::pair<double, double> speed_range_{0, 0};
};

}  // namespace ambient::viz
