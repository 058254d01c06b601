// Diagnostics: energy and its drift, momenta, constraint residual, vortex count and gap; a
// live plot of any column (drawn into the picture by ambient's plot code, see addPlot).
#include <algorithm>
#include <cmath>

#include "viewer/panel_layout.h"
#include "viewer/panels.h"

namespace ambient::viewer {
namespace {

// the value of column `name` in `row` (NaN when the run has no such column)
double value(const std::vector<std::string>& columns, const std::vector<double>& row, const std::string& name) {
  for (size_t i = 0; i < columns.size() && i < row.size(); ++i)
    if (columns[i] == name) return row[i];
  return NAN;
}

void lines(Session& session) {
  // the row at the sample on screen, and the first one for the energy drift
  std::vector<double> row, first;
  const long k = session.shownSample();
  session.history().read([&](const HistoryData& h) {
    if (h.status.generation != session.generation() || k < 0 || k >= static_cast<long>(h.rows.size())) return;
    row = h.rows[k];
    first = h.rows.front();
  });
  if (row.empty()) {
    ImGui::TextUnformatted("simulating...");
    return;
  }
  const auto& c = session.columns();
  const double e = value(c, row, "energy"), e0 = value(c, first, "energy");
  ImGui::Text("energy %.6g   drift %.2e", e, std::abs(e0) > 0 ? (e - e0) / std::abs(e0) : e - e0);
  if (session.spec().system == scene::SystemKind::Beanie) {
    for (size_t i = 1; i <= std::min<size_t>(3, session.spec().beanie.beanies.size()); ++i) {
      const std::string n = std::to_string(i);
      ImGui::Text("beanie %s: xi %.4g m/s", n.c_str(), value(c, row, "xi" + n));
      ImGui::Text("  J_LT %.4g  J_RW %.4g", value(c, row, "J_LT" + n), value(c, row, "J_RW" + n));
    }
    ImGui::Text("J_X %.5g  J_Y %.5g  residual %.1e", value(c, row, "J_X"), value(c, row, "J_Y"),
                value(c, row, "constraint_residual"));
  } else {
    ImGui::Text("vortices %d  min gap %.4g  L = (%.4g, %.4g)", static_cast<int>(value(c, row, "n_vortices")),
                value(c, row, "min_gap"), value(c, row, "Lx"), value(c, row, "Ly"));
    ImGui::Text("body velocity (%.4g, %.4g)", value(c, row, "u"), value(c, row, "v"));
  }
  const HistoryStatus st = session.status();
  ImGui::Text("sample %ld of %ld (every %.4g s)", k, st.samples, session.playback().timeline().sampleInterval());
}

}  // namespace

void drawDiagnosticsPanel(Session& session) {
  const float s = ImGui::GetFontSize() / 15;
  placeWindow(session, 10 * s, 320 * s, 300 * s, std::max(200 * s, ImGui::GetIO().DisplaySize.y - 330 * s));
  // no window background: the picture draws it under the plot (addPlot), one frame behind
  if (ImGui::Begin("Diagnostics", nullptr, ImGuiWindowFlags_NoBackground)) {
    lines(session);
    const auto& c = session.columns();
    int col = session.plotColumn();
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 10);
    if (ImGui::BeginCombo("plot", c[col].c_str())) {
      for (size_t i = 1; i < c.size(); ++i)
        if (ImGui::Selectable(c[i].c_str(), static_cast<int>(i) == col)) session.setPlotColumn(static_cast<int>(i));
      ImGui::EndCombo();
    }
    noteItem(session, "plot");
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const ImVec2 at = ImGui::GetCursorScreenPos();
    ImGui::Dummy(ImVec2(avail.x, std::max(avail.y, 60 * s)));
    const ImVec2 wp = ImGui::GetWindowPos(), ws = ImGui::GetWindowSize();
    if (!ImGui::IsWindowCollapsed())
      session.setPlotRect({wp.x, wp.y, ws.x, ws.y}, {at.x, at.y, avail.x, std::max(avail.y, 60 * s)});
  }
  ImGui::End();
}

}  // namespace ambient::viewer
