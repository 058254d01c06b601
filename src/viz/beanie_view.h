#pragma once
// Drawing beanies on a platform: the plate with its grid (so its recoil shows), each beanie's
// body, wheel a behind the centre of mass, rotor with a mark at φ, trails, ghosts of past poses,
// and the overlay with t, J_LT and J_RW. World frame by default, platform frame as an option.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "scene/scene_spec.h"
#include "sim/beanie_system.h"
#include "viz/camera.h"
#include "viz/frame.h"

namespace ambient::viz {

// everything the drawing needs from one instant of a beanie run
struct BeanieSample {
  double t = 0;                          // s
  Eigen::Vector2d platform{0, 0};        // platform position, world
  std::vector<sim::BeaniePose> beanies;  // relative to the platform
  sim::BeanieDiagnostics diag;
};
BeanieSample sampleBeanies(const sim::BeanieSystem& system, double t, const Eigen::VectorXd& y);

// the region a run visits, gathered in a cheap pre-pass so the camera can stay still
struct BeanieExtents {
  Extent world;     // beanie centres, world frame
  Extent relative;  // beanie centres, platform frame
  void add(const BeanieSample& s);
};

class BeanieView {
 public:
  // the view options, the system drawn (sizes of the bodies), the overlay's title and the
  // line/text scale relative to a 1080p frame
  BeanieView(const scene::ViewSpec& view, const sim::BeanieSystemSpec& model, std::string title,
             double scale, int width, int height);

  // the pre-pass result: fixes the "fit" camera and the plate size
  void setExtents(const BeanieExtents& extents);
  // appends one sample to the trails and ghosts; call in time order, at least once per frame
  void record(const BeanieSample& s);
  // the picture at sample s (s should be the last recorded sample)
  Frame build(const BeanieSample& s) const;

 private:
  struct Ghost {
    double t;
    std::vector<sim::BeaniePose> beanies;
    Eigen::Vector2d platform;
  };
  Eigen::Vector2d toView(const BeanieSample& s, int i) const;        // beanie centre in the view frame
  Eigen::Vector2d platformOffset(const Eigen::Vector2d& platform) const;  // plate origin in the view frame
  WorldRect camera(const BeanieSample& s) const;
  void drawPlatform(Panel& p, const BeanieSample& s) const;
  void drawTrails(Panel& p, double t) const;
  void drawGhosts(Panel& p, double t) const;
  void drawBeanie(Panel& p, int i, double x, double y, const sim::BeaniePose& pose, float alpha) const;
  void fillOverlay(Frame& f, const BeanieSample& s) const;
  bool layer(scene::Layer l) const;
  Color ground() const;  // what strokes are drawn over: the plate, or the background

  scene::ViewSpec view_;
  std::string title_;
  std::vector<double> wheel_a_;                // per beanie: wheel distance a, world units
  int width_, height_;
  bool platform_frame_;
  float pt_;                                   // px per point
  double body_;                                // body length scale, world units
  BeanieExtents extents_;
  std::vector<std::vector<Vec2>> trails_;      // per beanie, view frame
  std::vector<double> trail_t_;                // sample times of the trail points
  std::vector<Ghost> ghosts_;
};

}  // namespace ambient::viz
