// Panel plots: an opaque backing, then the plot recoloured for a dark panel.
#include "viewer/panel_plot.h"

namespace ambient::viewer {

viz::PlotArea drawPanelPlot(viz::Frame& frame, const std::array<float, 4>& window, const std::array<float, 4>& rect,
                            const viz::Plot& plot, viz::Color window_bg, float px_per_pt) {
  // opaque: the picture must not show through the plot
  viz::Panel back;
  back.viewport = {window[0], window[1], window[2], window[3]};
  back.world = {0, 1, 0, 1};
  back.background = {window_bg.r, window_bg.g, window_bg.b, 1};
  frame.panels.push_back(back);
  const size_t first = frame.panels.size();
  const viz::PlotArea area = viz::drawPlot(frame, {rect[0], rect[1], rect[2], rect[3]}, plot, px_per_pt);
  // light ink on the dark panel: recolour the plot's text and its dark one-colour lines (axes,
  // ticks); series drawn in panels use light colours
  for (size_t i = first; i < frame.panels.size(); ++i)
    for (viz::Item& item : frame.panels[i].items) {
      if (auto* t = std::get_if<viz::Text>(&item)) t->color = kPanelInk;
      if (auto* l = std::get_if<viz::Polyline>(&item); l && l->colors.empty() && l->color.r < 0.5f && l->color.g < 0.5f)
        l->color = kPanelInk;
    }
  return area;
}

}  // namespace ambient::viewer
