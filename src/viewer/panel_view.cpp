// View: camera, frame of reference, layers, trails, ghosts, arrows, streamlines.
#include <algorithm>

#include "scene/system_sections.h"
#include "viewer/panel_layout.h"
#include "viewer/panels.h"

namespace ambient::viewer {
namespace {

// what the View panel works on: the core it sends edits to, the view it lays out in
struct ViewPanel {
  SessionCore& core;
  ViewState& view;
  const scene::SceneSpec& spec() const { return core.spec(); }
  void fit() { core.fit(); }
  void edit(const std::string& key, const std::string& value) { core.edit(key, value); }
};

void combo(ViewPanel& session, const char* label, const std::string& key, const std::string& current,
           const std::vector<std::string>& options) {
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8);
  if (ImGui::BeginCombo(label, current.c_str())) {
    for (const std::string& o : options)
      if (ImGui::Selectable(o.c_str(), o == current)) session.edit(key, "\"" + o + "\"");
    ImGui::EndCombo();
  }
  noteItem(session.view, key);
}

bool has(const std::vector<std::string>& names, const char* name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

void layers(ViewPanel& session, const scene::ViewSpec& v, const std::vector<std::string>& all) {
  // not listed: the system's defaults, every layer but ghosts (on with view.ghosts > 0),
  // streamlines (view.streamlines) and the colour bar (view.arrow_speed_color), as the views say
  std::vector<std::string> on;
  for (const std::string& name : all) {
    const bool shown = v.layers.listed ? v.layers.has(name)
                                       : (name != "ghosts" || v.ghosts > 0) && (name != "streamlines" || v.streamlines) &&
                                             (name != "colorbar" || v.arrow_speed_color);
    if (shown) on.push_back(name);
  }
  bool changed = false;
  for (const std::string& name : all) {
    bool shown = has(on, name.c_str());
    if (ImGui::Checkbox(name.c_str(), &shown)) {
      changed = true;
      if (shown) on.push_back(name);
      else on.erase(std::remove(on.begin(), on.end(), name), on.end());
    }
    noteItem(session.view, "view.layers." + name);
  }
  if (!changed) return;
  std::string list = "[";
  for (size_t i = 0; i < on.size(); ++i) list += (i ? ", \"" : "\"") + on[i] + "\"";
  session.edit("view.layers", list + "]");
}

void drag(ViewPanel& session, const char* label, const std::string& key, double value, double lo, double hi) {
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8);
  double v = value;
  if (ImGui::DragScalar(label, ImGuiDataType_Double, &v, 0.05f, &lo, &hi, "%.3g") && v != value)
    session.edit(key, formatNumber(v));
  noteItem(session.view, key);
}

void integer(ViewPanel& session, const char* label, const std::string& key, int value, int lo, int hi) {
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8);
  int v = value;
  if (ImGui::DragInt(label, &v, 0.2f, lo, hi) && v != value) session.edit(key, std::to_string(v));
  noteItem(session.view, key);
}

void toggle(ViewPanel& session, const char* label, const std::string& key, bool value) {
  bool v = value;
  if (ImGui::Checkbox(label, &v)) session.edit(key, v ? "true" : "false");
  noteItem(session.view, key);
}

}  // namespace

void drawViewPanel(SessionCore& core, ViewState& view) {
  ViewPanel session{core, view};
  const float s = ImGui::GetFontSize() / 15;
  placeWindow(session.view, 10 * s, 10 * s, 300 * s, 300 * s);
  if (ImGui::Begin("View")) {
    const scene::ViewSpec& v = session.spec().view;
    // what the system draws decides which options apply (scene/system_sections.h)
    const scene::SystemSections* system = scene::findSystemSections(session.spec().system);
    const std::vector<std::string> all = system ? system->layers : std::vector<std::string>{};
    const char* modes[] = {"group", "fit", "follow", "fixed"};  // scene::CameraMode order
    if (ImGui::Button("Fit (F)")) session.fit();
    ImGui::SameLine();
    combo(session, "camera", "view.camera", modes[static_cast<int>(v.camera.mode)],
          {"group", "fit", "follow", "fixed"});
    // the frames the system's views implement (scene/system_sections.h)
    const std::vector<std::string> frame_options = system ? system->frames : std::vector<std::string>{"world"};
    combo(session, "frame", "view.frame", v.frame.c_str(), frame_options);
    if (ImGui::TreeNodeEx("layers", ImGuiTreeNodeFlags_DefaultOpen)) {
      layers(session, v, all);
      ImGui::TreePop();
    }
    drag(session, "trail, s (0 = all)", "view.trail", v.trail, 0, 1e6);
    toggle(session, "overlay box", "view.overlay", v.overlay);
    if (has(all, "ghosts")) {
      integer(session, "ghosts", "view.ghosts", v.ghosts, 0, 1000);
      drag(session, "ghost interval, s", "view.ghost_interval", v.ghost_interval, 0.01, 1e6);
    }
    if (has(all, "flow")) {
      integer(session, "arrows across", "view.arrows_x", v.arrows_x, 0, 400);
      toggle(session, "colour arrows by speed", "view.arrow_speed_color", v.arrow_speed_color);
      toggle(session, "streamlines", "view.streamlines", v.streamlines);
    }
  }
  ImGui::End();
}

}  // namespace ambient::viewer
