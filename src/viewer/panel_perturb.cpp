// Perturb (perturb mode, P): the drag's spring stiffness, a dropped circulation's strength and sign,
// an ejection's Γ and α, and the events recorded so far (each a [[event]] of the scene).
#include <string>

#include "study/perturb.h"
#include "viewer/panel_layout.h"
#include "viewer/panels.h"

namespace ambient::viewer {
namespace {

void number(SessionCore& core, ViewState& view, const char* label, const std::string& key, double& value, double lo, double hi,
            float speed) {
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8);
  ImGui::DragScalar(label, ImGuiDataType_Double, &value, speed, &lo, &hi, "%.3g");
  noteItem(view, key);
}

}  // namespace

void drawPerturbPanel(SessionCore& core, ViewState& view) {
  PerturbSettings& p = core.perturbSettings();
  if (!p.on) return;
  const float s = ImGui::GetFontSize() / 15;
  placeWindow(view, 320 * s, 10 * s, 280 * s, 210 * s);
  if (ImGui::Begin("Perturb", &p.on)) {
    const scene::SceneSpec& spec = core.spec();
    if (study::takesEvent(spec, study::kPushEvent)) {
      ImGui::TextUnformatted("drag a body: a spring pulls it");
      number(core, view, "stiffness N/m", "perturb.stiffness", p.stiffness, 0.01, 1e4, 0.05f);
    }
    if (study::takesDrop(spec)) {
      ImGui::Text("click the fluid: a %s", study::dropName(spec).c_str());
      number(core, view, "strength m^2/s", "perturb.strength", p.strength, 0.001, 100, 0.01f);
      ImGui::SameLine();
      if (ImGui::Button(p.sign > 0 ? "+ ccw" : "- cw")) p.sign = -p.sign;
      noteItem(view, "perturb.sign");
    }
    if (study::takesEvent(spec, study::kEjectEvent)) {
      number(core, view, "gamma m^2/s", "perturb.gamma", p.gamma, -100, 100, 0.01f);
      number(core, view, "alpha rad", "perturb.alpha", p.alpha, -7, 7, 0.01f);
      if (ImGui::Button("eject now (E)")) core.fireEjection();
      noteItem(view, "perturb.eject");
    }
    if (study::eventKinds(spec).empty()) ImGui::TextUnformatted("this system takes no events");
    const size_t n = core.recordedEvents().size();
    ImGui::Text("%zu recorded event%s", n, n == 1 ? "" : "s");
    if (n > 0) {
      ImGui::SameLine();
      if (ImGui::Button("clear")) core.clearEvents();
      noteItem(view, "perturb.clear");
    }
  }
  ImGui::End();
}

}  // namespace ambient::viewer
