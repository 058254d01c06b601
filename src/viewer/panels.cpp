// Panel placement, the panel dispatcher, Help and the controls list.
#include "viewer/panels.h"

#include <sstream>

#include "viewer/panel_layout.h"

namespace ambient::viewer {
namespace {

struct Control {
  const char* keys;
  const char* what;
};

constexpr Control kControls[] = {
    {"Space", "play / pause"},
    {"Right / Left", "step one frame forward / back"},
    {"R, Home / End", "restart / go to the end"},
    {"L", "loop on / off"},
    {"F", "fit the camera to the whole run"},
    {"drag (left button)", "pan the picture"},
    {"wheel", "zoom about the cursor"},
    {"P", "perturb mode on / off"},
    {"drag a body (P)", "pull it with a spring"},
    {"click the fluid (P)", "drop a point circulation"},
    {"E", "eject a pair (Perturb's gamma, alpha)"},
    {"Tab", "hide / show all panels"},
    {"H, F1", "this help"},
    {"Esc", "quit"},
    {"Ctrl+click a field", "type a value (Enter applies it)"},
    {"click the sweep curve", "load the run of that value"},
};

}  // namespace

void placeWindow(const ViewState& view, float x, float y, float w, float h) {
  const ImVec2 d = ImGui::GetIO().DisplaySize;
  const ImGuiCond when = view.relayout ? ImGuiCond_Always : ImGuiCond_FirstUseEver;
  ImGui::SetNextWindowPos(ImVec2(x < 0 ? d.x + x - w : x, y < 0 ? d.y + y - h : y), when);
  ImGui::SetNextWindowSize(ImVec2(w, h), when);
}

void noteItem(ViewState& view, const std::string& key) {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  view.widgets[key] = {a.x, a.y, b.x - a.x, b.y - a.y};
}

void noteWindow(ViewState& view, const std::string& key) {
  const ImVec2 p = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
  view.widgets[key] = {p.x, p.y, size.x, size.y};
}

namespace {
// the Esc row only where Esc closes something (the window, not a served page)
bool listed(const Control& c, bool esc_quits) { return esc_quits || std::string(c.keys) != "Esc"; }
}  // namespace

std::string controlsHelp(bool esc_quits) {
  std::ostringstream s;
  for (const Control& c : kControls)
    if (listed(c, esc_quits)) s << "  " << c.keys << std::string(22 - std::string(c.keys).size(), ' ') << c.what << "\n";
  return s.str();
}

void drawHelpPanel(SessionCore& core, ViewState& view) {
  PanelsShown& shown = view.panels;
  if (!shown.help) return;
  const ImVec2 d = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(d.x * 0.5f, d.y * 0.4f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  // as wide as its longest row (a fixed width cut the long ones off)
  if (ImGui::Begin("Help", &shown.help, ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_AlwaysAutoResize)) {
    if (ImGui::BeginTable("keys", 2)) {
      for (const Control& c : kControls) {
        if (!listed(c, view.esc_quits)) continue;
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(c.keys);
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(c.what);
      }
      ImGui::EndTable();
    }
  }
  ImGui::End();
}

void drawPanels(SessionCore& core, ViewState& view) {
  const PanelsShown& shown = view.panels;
  if (shown.playback) drawPlaybackPanel(core, view);
  if (shown.scene) drawScenePanel(core, view);
  if (shown.view) drawViewPanel(core, view);
  if (shown.diagnostics) drawDiagnosticsPanel(core, view);
  if (shown.sweep) drawSweepPanel(core, view);
  drawPerturbPanel(core, view);
  drawHelpPanel(core, view);
}

}  // namespace ambient::viewer
