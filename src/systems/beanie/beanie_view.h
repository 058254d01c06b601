#pragma once
// Drawing beanies on a platform: the plate with its grid (so its recoil shows), each beanie's
// body, wheel a behind the centre of mass, rotor with a mark at φ, trails, ghosts of past poses,
// and the overlay with t, J_LT and J_RW. World frame by default, platform frame as an option.
// The picture at t is built from the run's history (the animation owns it): trails and ghosts
// are the samples before t.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "scene/scene_spec.h"
#include "sim/beanie_system.h"
#include "viz/camera.h"
#include "viz/camera_track.h"
#include "viz/frame.h"
#include "viz/history.h"

namespace ambient::viz {

// everything the drawing needs from one instant of a beanie run
struct BeanieSample {
  double t = 0;                          // s
  Eigen::Vector2d platform{0, 0};        // platform position, world
  std::vector<sim::BeaniePose> beanies;  // relative to the platform
  sim::BeanieDiagnostics diag;
};
BeanieSample sampleBeanies(const sim::BeanieSystem& system, double t, const Eigen::VectorXd& y);
using BeanieHistory = History<BeanieSample>;

// the places of one sample: what the cameras need of it
struct BeaniePlaces {
  double t = 0;                           // s
  Eigen::Vector2d platform{0, 0};         // world
  std::vector<Eigen::Vector2d> beanies;   // centres, relative to the platform
};

// the region a run visits and where everything is at each sample, gathered in a cheap pre-pass
// so that the fit camera can stay still and the group camera can look ahead
struct BeanieExtents {
  Extent world;     // beanie centres, world frame
  Extent relative;  // beanie centres, platform frame
  std::vector<BeaniePlaces> places;  // in time order
  void add(const BeanieSample& s);
};

class BeanieView {
 public:
  // the view options, the system drawn (sizes of the bodies), the overlay's title and the
  // line/text scale relative to a 1080p frame
  BeanieView(const scene::ViewSpec& view, const sim::BeanieSystemSpec& model, std::string title,
             double scale, int width, int height);

  // the pre-pass result: fixes the "fit" camera and the group camera's track
  void setExtents(const BeanieExtents& extents);
  // the camera's rectangle at time t (sample s at t)
  WorldRect camera(double t, const BeanieSample& s) const;
  // the picture at time t, which `history` must hold a sample at; trails and ghosts are its
  // samples up to t
  Frame build(const BeanieHistory& history, double t) const;

 private:
  Eigen::Vector2d toView(const BeanieSample& s, int i) const;        // beanie centre in the view frame
  Eigen::Vector2d platformOffset(const Eigen::Vector2d& platform) const;  // plate origin in the view frame
  Extent subject(const BeaniePlaces& s) const;  // what group and follow keep in view
  void drawPlatformMark(Panel& p, const BeanieSample& s) const;
  void drawPlatform(Panel& p, const BeanieSample& s) const;
  void drawTrails(Panel& p, const BeanieHistory& h, double t) const;
  void drawGhosts(Panel& p, const BeanieHistory& h, double t) const;
  void drawBeanie(Panel& p, int i, double x, double y, const sim::BeaniePose& pose, float alpha) const;
  void fillOverlay(Frame& f, const BeanieSample& s) const;
  bool layer(const std::string& name) const;
  Color ground() const;  // what strokes are drawn over: the plate, or the background

  scene::ViewSpec view_;
  std::string title_;
  std::vector<double> wheel_a_;                // per beanie: wheel distance a, world units
  int width_, height_;
  bool platform_frame_;
  float pt_;                                   // px per point
  double body_;                                // body length scale, world units
  BeanieExtents extents_;
  CameraTrack track_;           // the subject over extents_.places, smoothed
  size_t tracked_ = 0;          // extents_.places [0, tracked_) are in track_
  bool platform_moves_;         // free or tethered: the platform is an agent
};

}  // namespace ambient::viz
