#pragma once
// SceneSpec: a validated scene file, one struct per section. scene::load fills it; sim/
// models are built from it, viz/ reads its view options, app/ its render settings.
#include <any>
#include <optional>
#include <string>
#include <vector>

#include "sim/beanie_system.h"
#include "sim/integrator.h"
#include "sim/vortex_system.h"

namespace ambient::scene {

// straight sRGB colour, components in [0, 1] (viz converts it to its own Color)
struct Rgba {
  float r = 0, g = 0, b = 0, a = 1;
};

// [simulate]
struct SimulateSpec {
  double t_end = 60;     // s, simulated span
  double rtol = 1e-8;
  double atol = 1e-10;
  long max_steps = 5'000'000;  // a run needing more stops with a message (tighten rtol/atol)
  sim::IntegratorOptions integrator() const {
    sim::IntegratorOptions o;
    o.rtol = rtol;
    o.atol = atol;
    o.max_steps = max_steps;
    return o;
  }
};

enum class PngLevel { Fast, Small };   // zlib effort of PNG output

// [render]
struct RenderSpec {
  int width = 1280, height = 720;    // px
  double fps = 30;                   // frames per second of video
  double duration = 0;               // s of video onto which [0, t_end] is mapped; 0 = t_end
  std::optional<double> at;          // default time of a still, s (else t_end)
  int crf = 20;                      // libx264 constant rate factor
  std::string preset = "veryfast";   // libx264 preset
  int msaa = 0;                      // samples (0 = analytic anti-aliasing)
  PngLevel png = PngLevel::Fast;     // png = "fast" | "small"
  double scale = 1;                  // line width / text scale relative to a 1080p frame
  double sweep_seconds = 2;          // --sweep: s of video per sweep value
};

// The typed view options (as MuJoCo's mjvOption / mjvCamera): scene/ validates the strings of
// a scene file once and fills these; viz/ reads only them.

// which world rectangle is shown; pan and zoom edit only this
// group: frames the followed subject at every time, zooming smoothly; fit: the whole run, fixed;
// follow: centred on the subject at a constant zoom; fixed: center and span
enum class CameraMode { Group, Fit, Follow, Fixed };
// whom the group and follow cameras keep in view ([view] follow): "all" (every agent), or a
// subject the scene's system names (SystemSections::follow reads it)
struct FollowSpec {
  std::string target = "all";
  int index = 0;                     // 0-based agent of a numbered target
};
struct CameraSpec {
  CameraMode mode = CameraMode::Group;
  FollowSpec follow;
  double center_x = 0, center_y = 0; // fixed camera centre, world units
  double span = 0;                   // world units visible vertically (0 = automatic; group:
                                     // the least span)
  double smoothing = 0.5;            // group/follow: the camera's smoothing time, s of video
  double smoothing_sim = 0;          // the same in simulated seconds (set by the loader)
};

// the [view] layers listed, by the names the system declares (SystemSections::layers)
struct LayerSet {
  bool listed = false;               // false: the view draws its system's defaults
  std::vector<std::string> on;
  bool has(const std::string& name) const {
    for (const std::string& n : on)
      if (n == name) return true;
    return false;
  }
  void set(const std::string& name, bool v = true) {
    listed = true;
    if (v == has(name)) return;
    if (v) on.push_back(name);
    else std::erase(on, name);
  }
};

// [view]: what to draw and how (consumed by viz/)
struct ViewSpec {
  std::string frame = "world";       // of trajectories and camera: one of the system's frames
  CameraSpec camera;
  LayerSet layers;
  double trail = 0;                  // s of trail behind each agent; 0 = the whole run
  int ghosts = 0;                    // past poses drawn faintly
  double ghost_interval = 1;         // s between ghosts
  bool overlay = true;               // title / time / diagnostics box
  Rgba background{1, 1, 1, 1};
  Rgba platform{0.93f, 0.92f, 0.88f, 1};
  double plate_w = 0, plate_h = 0;   // [platform] size: drawn plate, m (0: unbounded)
  std::vector<Rgba> palette;         // per agent colour; r < 0 = built-in palette
  std::vector<std::string> labels;   // per agent legend label ("" = "beanie i")
  // vortex scenes
  int arrows_x = 40, arrows_y = 0;   // flow-field arrow grid (0 = from aspect ratio)
  bool arrow_speed_color = false;    // colour arrows by speed with a colour bar
  bool streamlines = false;
};

// [sweep]: a batch of runs over one parameter
struct SweepSpec {
  bool present = false;
  std::string parameter;             // any scene key, e.g. "platform.omega", "beanie.2.phi"
  std::string parameter_where;       // file:line:col of the parameter, for error messages
  std::vector<double> values;
  bool drive_frequency = false;      // the parameter is the system's drive frequency (its
                                     // finish_sweep says; ω_nat, ω_mod apply)
  std::string metric = "mean_forward_speed";  // one of the system's SystemSections::sweep_metrics
  double T = 400;                    // mean_forward_speed: end time, s
  int periods = 3;                   // drive periods averaged before T
  std::string frame = "platform";    // of the forward speed: "platform" or "world"
  int beanie = 1;                    // 1-based agent the metric measures
  double tol = 1e-6;                 // asymptotic_headings: convergence tolerance
  double t_max = 5000;               // cap, s
};

enum class PanelKind { Timeseries, Sweep, Paths, Snapshot };
enum class SweepMark { OmegaNat, OmegaMod };   // vertical lines of a sweep panel
enum class SweepY { XiMean, ThetaInf, DTheta };  // the metric column a sweep panel plots
enum class SweepX { Parameter, MassRatio };      // the parameter, or platform.M over beanie 1's m

// one panel of a [figure]: a plot or a picture of the system
struct PanelSpec {
  PanelKind kind = PanelKind::Timeseries;
  std::string title, xlabel, ylabel;
  bool xlog = false, ylog = false;
  std::vector<double> xlim, ylim;    // empty = automatic
  std::vector<std::string> series;   // timeseries: CSV columns against t ("J_RW1", "theta1")
  std::vector<std::string> labels;   // legend entries (default: series or family values)
  std::vector<std::string> set;      // overrides for this panel's runs ("beanie.1.C=0.5")
  std::string family;                // one run per value of this key (timeseries, paths)
  std::vector<double> values;        // its values
  std::vector<SweepMark> marks;      // sweep: vertical lines, in the order given
  std::vector<double> t;             // [t0, t1] window of the runs (default [0, t_end])
  double at = -1;                    // snapshot: time, s (< 0: t_end)
  SweepY y = SweepY::XiMean;         // sweep: metric column plotted (ThetaInf: all headings)
  SweepX x = SweepX::Parameter;
};

// [figure]: a still built of panels (plots, snapshots) for a paper or slides
struct FigureSpec {
  bool present = false;
  double width_in = 6.4, height_in = 4.8;  // inches
  double dpi = 150;                        // px per inch
  std::string title;
  int columns = 0;                         // panels per row; 0 = all in one row
  std::vector<PanelSpec> panels;
};

struct SceneSpec {
  std::string path;                  // file it came from
  std::string title;
  // the system: its registered name ([scene] system, scene/system_sections.h) and its
  // parameters, of the type that system's entry reads and its runs take
  std::string system = "beanie";
  std::any model = sim::BeanieSystemSpec{};
  SimulateSpec simulate;
  RenderSpec render;
  ViewSpec view;
  SweepSpec sweep;
  FigureSpec figure;
  std::vector<std::string> overrides;   // the --set options applied, in order

  // the model as a T; throws std::bad_any_cast when the system's parameters are another type
  template <class T> const T& modelAs() const { return std::any_cast<const T&>(model); }
  template <class T> T& modelAs() { return std::any_cast<T&>(model); }
  // the built-in systems' parameters
  const sim::BeanieSystemSpec& beanie() const { return modelAs<sim::BeanieSystemSpec>(); }
  sim::BeanieSystemSpec& beanie() { return modelAs<sim::BeanieSystemSpec>(); }
  const sim::VortexSystemSpec& vortex() const { return modelAs<sim::VortexSystemSpec>(); }
  sim::VortexSystemSpec& vortex() { return modelAs<sim::VortexSystemSpec>(); }
};

}  // namespace ambient::scene
