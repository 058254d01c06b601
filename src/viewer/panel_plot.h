#pragma once
// A plot inside a panel, drawn into the picture with viz/plot (ambient's own plot code): the
// window's background as an opaque backing, the plot in light ink over it. The panels that
// show a plot are drawn without a background of their own (the picture is one frame behind).
#include <array>

#include "viz/frame.h"
#include "viz/plot.h"

namespace ambient::viewer {

// Adds the backing over `window` and `plot` inside `rect` (both x, y, w, h px) to `frame`;
// `window_bg` is the panel's background colour. Returns where the data went.
viz::PlotArea drawPanelPlot(viz::Frame& frame, const std::array<float, 4>& window, const std::array<float, 4>& rect,
                            const viz::Plot& plot, viz::Color window_bg, float px_per_pt);

// the light ink of panel plots (text, axes, the playhead)
inline constexpr viz::Color kPanelInk{0.85f, 0.85f, 0.85f, 1};

}  // namespace ambient::viewer
