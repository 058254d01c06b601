// The Diagnostics panel's live plot, drawn into the picture with viz/plot (ambient's own plot
// code) under the panel's text (see panel_plot.h).
#include <imgui.h>

#include "viewer/panel_plot.h"
#include "viewer/session.h"
#include "viewer/ui_context.h"
#include "viz/plot.h"

namespace ambient::viewer {

void Session::addPlot(viz::Frame& frame) {
  if (!plot_window_ || !plot_rect_) return;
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
  plot.marks.push_back({playback_->time(), "", kPanelInk, false});
  ui_->makeCurrent();
  const ImVec4 bg = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
  drawPanelPlot(frame, *plot_window_, *plot_rect_, plot, {bg.x, bg.y, bg.z, 1}, 1.1f * ui_scale_);
}

}  // namespace ambient::viewer
