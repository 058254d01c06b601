// The Diagnostics panel's live plot, drawn into the picture with viz/plot (ambient's own plot
// code) under the panel's text: a backing panel in the window's colour, then the plot.
#include <imgui.h>

#include "viewer/session.h"
#include "viewer/ui_context.h"
#include "viz/plot.h"

namespace ambient::viewer {

void Session::addPlot(viz::Frame& frame) {
  if (!plot_window_ || !plot_rect_) return;
  // the window's own background (the panel is drawn without one)
  ui_->makeCurrent();
  const ImVec4 bg = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
  const auto& w = *plot_window_;
  viz::Panel back;
  back.viewport = {w[0], w[1], w[2], w[3]};
  back.world = {0, 1, 0, 1};
  back.background = {bg.x, bg.y, bg.z, 1};  // opaque: the picture must not show through the plot
  frame.panels.push_back(back);

  // the column against t up to the sample on screen
  viz::PlotSeries series;
  series.color = {0.35f, 0.75f, 1.0f, 1};
  series.width_pt = 1.2f;
  history_.read([&](const HistoryData& h) {
    if (h.status.generation != generation_) return;
    const long last = std::min<long>(shown_sample_, static_cast<long>(h.rows.size()) - 1);
    for (long k = 0; k <= last; ++k) {
      series.x.push_back(h.rows[k][0]);
      series.y.push_back(h.rows[k][plot_column_]);
    }
  });
  viz::Plot plot;
  plot.axes.xlabel = "t";
  plot.axes.ylabel = columns_[plot_column_];
  plot.axes.xlim = std::make_pair(0.0, playback_->timeline().t_end);
  plot.axes.legend = false;
  plot.series.push_back(std::move(series));
  const viz::Color ink{0.85f, 0.85f, 0.85f, 1};
  plot.marks.push_back({playback_->time(), "", ink, false});
  const auto& r = *plot_rect_;
  const size_t first = frame.panels.size();
  viz::drawPlot(frame, {r[0], r[1], r[2], r[3]}, plot, 1.1f * ui_scale_);
  // light ink on the dark panel: recolour the plot's text and axes
  for (size_t i = first; i < frame.panels.size(); ++i)
    for (viz::Item& item : frame.panels[i].items) {
      if (auto* t = std::get_if<viz::Text>(&item)) t->color = ink;
      if (auto* l = std::get_if<viz::Polyline>(&item); l && l->colors.empty() && l->color.r < 0.5f && l->color.g < 0.5f)
        l->color = ink;
    }
}

}  // namespace ambient::viewer
