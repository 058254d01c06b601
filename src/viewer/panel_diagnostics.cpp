// Diagnostics: every diagnostics column at the sample on screen (energy and its drift, momenta,
// the constraint residual, counts and gaps: the columns of `ambient simulate`), the
// integrator's step size there, and a live
// plot of any column (drawn into the picture by ambient's plot code, see addPlot).
#include <algorithm>
#include <cmath>

#include "viewer/panel_layout.h"
#include "viewer/panels.h"

namespace ambient::viewer {
namespace {

void values(SessionCore& core, ViewState& view) {
  // the row at the sample on screen, and the first one for the energy drift
  std::vector<double> row, first;
  double step = 0;
  const long k = core.shownSample();
  core.history().read([&](const HistoryData& h) {
    const long i = k - h.status.dropped;  // the cap may have dropped the oldest samples
    if (h.status.generation != core.generation() || i < 0 || i >= static_cast<long>(h.rows.size())) return;
    row = h.rows[i];
    first = h.rows.front();
    step = h.steps[i];
  });
  if (row.empty()) {
    ImGui::TextUnformatted("simulating...");
    return;
  }
  const auto& c = core.columns();
  const auto energy = std::find(c.begin(), c.end(), "energy");
  if (energy != c.end()) {
    const size_t i = energy - c.begin();
    const double e = row[i], e0 = first[i];
    ImGui::Text("energy %.6g   drift %.2e", e, std::abs(e0) > 0 ? (e - e0) / std::abs(e0) : e - e0);
  }
  const HistoryStatus st = core.status();
  ImGui::Text("sample %ld of %ld (every %.4g s)", k, st.samples, core.playback().timeline().sampleInterval());
  // the integrator's last accepted step before this sample (adaptive: it follows the dynamics)
  // (NaN: the system's run does not say)
  if (std::isnan(step)) ImGui::TextUnformatted("step size \u2014");
  else if (step > 0) ImGui::Text("step size %.3g s", step);
  else ImGui::TextUnformatted("step size: none yet (the start)");
  // every column, name and value
  const float h = ImGui::GetTextLineHeightWithSpacing() * 5.5f;
  if (ImGui::BeginTable("columns", 2, ImGuiTableFlags_ScrollY | ImGuiTableFlags_RowBg, ImVec2(0, h))) {
    for (size_t i = 1; i < c.size() && i < row.size(); ++i) {
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(c[i].c_str());
      ImGui::TableNextColumn();
      ImGui::Text("%.6g", row[i]);
    }
    ImGui::EndTable();
  }
}

}  // namespace

void drawDiagnosticsPanel(SessionCore& core, ViewState& view) {
  const float s = ImGui::GetFontSize() / 15;
  placeWindow(view, 10 * s, 320 * s, 300 * s, std::max(200 * s, ImGui::GetIO().DisplaySize.y - 330 * s));
  // no window background: the picture draws it under the plot (addPlot), one frame behind
  if (ImGui::Begin("Diagnostics", nullptr, ImGuiWindowFlags_NoBackground)) {
    values(core, view);
    const auto& c = core.columns();
    int col = core.plotColumn();
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 10);
    if (ImGui::BeginCombo("plot", c[col].c_str())) {
      for (size_t i = 1; i < c.size(); ++i)
        if (ImGui::Selectable(c[i].c_str(), static_cast<int>(i) == col)) core.setPlotColumn(static_cast<int>(i));
      ImGui::EndCombo();
    }
    noteItem(view, "plot");
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const ImVec2 at = ImGui::GetCursorScreenPos();
    ImGui::Dummy(ImVec2(avail.x, std::max(avail.y, 60 * s)));
    const ImVec2 wp = ImGui::GetWindowPos(), ws = ImGui::GetWindowSize();
    if (!ImGui::IsWindowCollapsed()) {
      view.plot_window = {wp.x, wp.y, ws.x, ws.y};
      view.plot_rect = {at.x, at.y, avail.x, std::max(avail.y, 60 * s)};
    }
  }
  ImGui::End();
}

}  // namespace ambient::viewer
