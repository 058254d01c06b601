#pragma once
// Flow-field drawings shared by vortex figures: normalized arrows on a grid ("unit arrows":
// direction only, magnitude optionally in colour), stream-function contours, a colour bar.
#include <complex>
#include <functional>
#include <vector>

#include "viz/frame.h"

namespace ambient::viz {

using VelocityField = std::function<std::complex<double>(std::complex<double>)>;  // u + i v
using ScalarField = std::function<double(std::complex<double>)>;
using Inside = std::function<bool(std::complex<double>)>;   // points that get no arrow

struct ArrowGridOptions {
  int nx = 40, ny = 0;          // arrows across and down (ny = 0: square cells)
  bool speed_color = false;     // colour by log speed (viridis) instead of `color`
  Color color{0.35f, 0.38f, 0.45f, 1};
  float shaft_px = 1.4f, head_px = 6.0f;
  double speed_min = 0, speed_max = 0;   // colour range; both 0 = from the field (log scale)
};

// unit arrows centred on grid cells of `rect`; returns the speed range used for colour
std::pair<double, double> addArrowGrid(std::vector<Item>& items, const WorldRect& rect,
                                       const VelocityField& velocity, const Inside& skip,
                                       const ArrowGridOptions& options);

// contours of `psi` at `levels` evenly spaced values over rect (marching squares on nx × ny)
void addContours(std::vector<Item>& items, const WorldRect& rect, const ScalarField& psi,
                 const Inside& skip, int nx, int ny, int levels, Color color, float width_px);

// a vertical viridis colour bar in pixel space with its min/max labels (log scale)
void addColorBar(Frame& frame, const PixelRect& where, double vmin, double vmax,
                 const std::string& label, float text_px);

}  // namespace ambient::viz
