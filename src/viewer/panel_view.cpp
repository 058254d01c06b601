// View: camera, frame of reference, layers, trails, ghosts, arrows, streamlines.
#include <algorithm>

#include "viewer/panel_layout.h"
#include "viewer/panels.h"

namespace ambient::viewer {
namespace {

void combo(Session& session, const char* label, const std::string& key, const std::string& current,
           const std::vector<std::string>& options) {
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8);
  if (ImGui::BeginCombo(label, current.c_str())) {
    for (const std::string& o : options)
      if (ImGui::Selectable(o.c_str(), o == current)) session.edit(key, "\"" + o + "\"");
    ImGui::EndCombo();
  }
  noteItem(session, key);
}

void layers(Session& session, const scene::ViewSpec& v, bool beanie) {
  // an empty list means the system's defaults: every layer but ghosts (on with view.ghosts > 0),
  // streamlines (view.streamlines) and the colour bar (view.arrow_speed_color), as the views say
  const std::vector<std::string> all = beanie
      ? std::vector<std::string>{"platform", "trail", "ghosts", "beanie", "overlay"}
      : std::vector<std::string>{"flow", "streamlines", "trails", "vortices", "body", "path", "colorbar", "overlay"};
  std::vector<std::string> on = v.layers;
  if (on.empty())
    for (const std::string& name : all)
      if ((name != "ghosts" || v.ghosts > 0) && (name != "streamlines" || v.streamlines) &&
          (name != "colorbar" || v.arrow_speed_color))
        on.push_back(name);
  bool changed = false;
  for (const std::string& name : all) {
    bool shown = std::find(on.begin(), on.end(), name) != on.end();
    if (ImGui::Checkbox(name.c_str(), &shown)) {
      changed = true;
      if (shown) on.push_back(name);
      else on.erase(std::remove(on.begin(), on.end(), name), on.end());
    }
    noteItem(session, "view.layers." + name);
  }
  if (!changed) return;
  std::string list = "[";
  for (size_t i = 0; i < on.size(); ++i) list += (i ? ", \"" : "\"") + on[i] + "\"";
  session.edit("view.layers", list + "]");
}

void drag(Session& session, const char* label, const std::string& key, double value, double lo, double hi) {
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8);
  double v = value;
  if (ImGui::DragScalar(label, ImGuiDataType_Double, &v, 0.05f, &lo, &hi, "%.3g") && v != value)
    session.edit(key, formatNumber(v));
  noteItem(session, key);
}

void integer(Session& session, const char* label, const std::string& key, int value, int lo, int hi) {
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8);
  int v = value;
  if (ImGui::DragInt(label, &v, 0.2f, lo, hi) && v != value) session.edit(key, std::to_string(v));
  noteItem(session, key);
}

void toggle(Session& session, const char* label, const std::string& key, bool value) {
  bool v = value;
  if (ImGui::Checkbox(label, &v)) session.edit(key, v ? "true" : "false");
  noteItem(session, key);
}

}  // namespace

void drawViewPanel(Session& session) {
  const float s = ImGui::GetFontSize() / 15;
  placeWindow(session, 10 * s, 10 * s, 300 * s, 300 * s);
  if (ImGui::Begin("View")) {
    const scene::ViewSpec& v = session.spec().view;
    const bool beanie = session.spec().system == scene::SystemKind::Beanie;
    if (ImGui::Button("Fit (F)")) session.fit();
    ImGui::SameLine();
    combo(session, "camera", "view.camera", v.camera, {"fit", "follow", "fixed"});
    combo(session, "frame", "view.frame", v.frame, beanie ? std::vector<std::string>{"world", "platform"}
                                                          : std::vector<std::string>{"world", "body"});
    if (ImGui::TreeNodeEx("layers", ImGuiTreeNodeFlags_DefaultOpen)) {
      layers(session, v, beanie);
      ImGui::TreePop();
    }
    drag(session, "trail, s (0 = all)", "view.trail", v.trail, 0, 1e6);
    toggle(session, "overlay box", "view.overlay", v.overlay);
    if (beanie) {
      integer(session, "ghosts", "view.ghosts", v.ghosts, 0, 1000);
      drag(session, "ghost interval, s", "view.ghost_interval", v.ghost_interval, 0.01, 1e6);
    } else {
      integer(session, "arrows across", "view.arrows_x", v.arrows_x, 0, 400);
      toggle(session, "colour arrows by speed", "view.arrow_speed_color", v.arrow_speed_color);
      toggle(session, "streamlines", "view.streamlines", v.streamlines);
    }
  }
  ImGui::End();
}

}  // namespace ambient::viewer
