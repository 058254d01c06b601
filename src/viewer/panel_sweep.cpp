// Sweep (scenes with a [sweep]): the response curve as it is computed, with progress and
// cancel, the current value of the swept parameter marked; a click on a point loads its run.
#include <algorithm>

#include "study/figure_panels.h"
#include "viewer/panel_layout.h"
#include "viewer/panels.h"

namespace ambient::viewer {
namespace {

const ImVec4 kDim(0.65f, 0.65f, 0.65f, 1.0f);
const ImVec4 kRefused(1.0f, 0.45f, 0.35f, 1.0f);

void progressLine(SessionCore& core, ViewState& view, SweepCurve& curve) {
  const SweepProgress p = curve.progress();
  if (p.running) {
    const float f = p.total > 0 ? static_cast<float>(p.done) / static_cast<float>(p.total) : 0;
    const std::string label = std::to_string(p.done) + " of " + std::to_string(p.total) + " values";
    ImGui::ProgressBar(f, ImVec2(ImGui::GetFontSize() * 14, 0), label.c_str());
    ImGui::SameLine();
    if (ImGui::Button("Cancel##sweep")) curve.cancel();
    noteItem(view, "sweep.cancel");
    return;
  }
  ImGui::Text("%ld of %ld values%s", p.done, p.total, p.canceled ? " (cancelled)" : "");
  if (p.canceled || !p.error.empty()) {
    ImGui::SameLine();
    if (ImGui::Button("Compute##sweep")) core.restartSweep();
    noteItem(view, "sweep.compute");
  }
  if (!p.error.empty()) {
    ImGui::PushTextWrapPos(0);
    ImGui::TextColored(kRefused, "%s", p.error.c_str());
    ImGui::PopTextWrapPos();
  }
}

}  // namespace

void drawSweepPanel(SessionCore& core, ViewState& view) {
  SweepCurve* curve = core.sweep();
  if (!curve) return;
  const float s = ImGui::GetFontSize() / 15;
  placeWindow(view, 320 * s, 10 * s, 440 * s, 270 * s);
  // no window background: the picture draws it under the curve (addSweepPlot)
  if (ImGui::Begin("Sweep", &view.panels.sweep, ImGuiWindowFlags_NoBackground)) {
    const std::string& key = core.spec().sweep.parameter;
    const auto now = core.sweptValue();
    ImGui::Text("%s = %s", study::prettyKey(key).c_str(), now ? formatNumber(*now).c_str() : "?");
    ImGui::SameLine();
    ImGui::TextColored(kDim, "click a point to load its run");
    progressLine(core, view, *curve);
    // the curve's area: drawn into the picture, clicks land on this invisible button
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const ImVec2 at = ImGui::GetCursorScreenPos();
    const ImVec2 size(std::max(avail.x, 60 * s), std::max(avail.y, 60 * s));
    ImGui::InvisibleButton("curve", size);
    noteItem(view, "sweep.curve");
    if (ImGui::IsItemClicked()) {
      const ImVec2 m = ImGui::GetIO().MousePos;
      if (const auto i = view.sweepValueAt(m.x, m.y, 12 * s)) core.loadSweepValue(*i);
    }
    const ImVec2 wp = ImGui::GetWindowPos(), ws = ImGui::GetWindowSize();
    if (!ImGui::IsWindowCollapsed()) view.sweep_window = {wp.x, wp.y, ws.x, ws.y}, view.sweep_rect = {at.x, at.y, size.x, size.y};
  }
  ImGui::End();
}

}  // namespace ambient::viewer
