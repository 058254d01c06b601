#pragma once
// SceneSpec: a validated scene file, one struct per section. scene::load fills it; sim/
// models are built from it, viz/ reads its view options, app/ its render settings.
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

enum class SystemKind { Beanie, Vortex };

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

// [render]
struct RenderSpec {
  int width = 1280, height = 720;    // px
  double fps = 30;                   // frames per second of video
  double duration = 0;               // s of video onto which [0, t_end] is mapped; 0 = t_end
  std::optional<double> at;          // default time of a still, s (else t_end)
  int crf = 20;                      // libx264 constant rate factor
  std::string preset = "veryfast";   // libx264 preset
  int msaa = 0;                      // samples (0 = analytic anti-aliasing)
  std::string png = "fast";          // fast | small
  double scale = 1;                  // line width / text scale relative to a 1080p frame
  double sweep_seconds = 2;          // --sweep: s of video per sweep value
};

// [view]: what to draw and how (consumed by viz/)
struct ViewSpec {
  std::string frame = "world";       // world | platform: frame of trajectories and camera
  std::string camera = "fit";        // fit (whole run, fixed) | follow | fixed
  double center_x = 0, center_y = 0; // fixed camera centre, world units
  double span = 0;                   // world units visible vertically (0 = automatic)
  std::vector<std::string> layers;   // empty = the system's defaults
  double trail = 0;                  // s of trail behind each agent; 0 = the whole run
  int ghosts = 0;                    // past poses drawn faintly
  double ghost_interval = 1;         // s between ghosts
  bool overlay = true;               // title / time / diagnostics box
  Rgba background{1, 1, 1, 1};
  Rgba platform{0.93f, 0.92f, 0.88f, 1};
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
  std::string metric = "mean_forward_speed";   // | asymptotic_headings
  double T = 400;                    // mean_forward_speed: end time, s
  int periods = 3;                   // drive periods averaged before T
  std::string frame = "platform";    // platform | world velocity
  int beanie = 1;                    // 1-based
  double tol = 1e-6;                 // asymptotic_headings: convergence tolerance
  double t_max = 5000;               // cap, s
};

// one panel of a [figure]: a plot or a picture of the system
struct PanelSpec {
  std::string kind = "timeseries";   // timeseries | sweep | paths | snapshot
  std::string title, xlabel, ylabel;
  bool xlog = false, ylog = false;
  std::vector<double> xlim, ylim;    // empty = automatic
  std::vector<std::string> series;   // timeseries: CSV columns against t ("J_RW1", "theta1")
  std::vector<std::string> labels;   // legend entries (default: series or family values)
  std::vector<std::string> set;      // overrides for this panel's runs ("beanie.1.C=0.5")
  std::string family;                // one run per value of this key (timeseries, paths)
  std::vector<double> values;        // its values
  std::vector<std::string> marks;    // sweep: vertical lines: omega_nat, omega_mod
  std::vector<double> t;             // [t0, t1] window of the runs (default [0, t_end])
  double at = -1;                    // snapshot: time, s (< 0: t_end)
  std::string y = "xi_mean";         // sweep: metric column plotted ("theta_inf": all headings)
  std::string x = "";                // sweep: "M/m" plots platform.M over beanie 1's m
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
  SystemKind system = SystemKind::Beanie;
  sim::BeanieSystemSpec beanie;
  sim::VortexSystemSpec vortex;
  SimulateSpec simulate;
  RenderSpec render;
  ViewSpec view;
  SweepSpec sweep;
  FigureSpec figure;
  std::vector<std::string> overrides;   // the --set options applied, in order
};

}  // namespace ambient::scene
