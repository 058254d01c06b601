// Scene: every parameter with its unit and the validator's limit; refusals shown in place.
#include "viewer/panel_layout.h"
#include "viewer/panels.h"
#include "viewer/parameters.h"

namespace ambient::viewer {
namespace {

const ImVec4 kRefused(1.0f, 0.45f, 0.35f, 1.0f);
const ImVec4 kDim(0.65f, 0.65f, 0.65f, 1.0f);

void refusal(SessionCore& core, ViewState& view, const std::string& key) {
  auto it = core.refusals().find(key);
  if (it == core.refusals().end()) return;
  ImGui::PushTextWrapPos(0);
  ImGui::TextColored(kRefused, "refused: %s", it->second.c_str());
  ImGui::PopTextWrapPos();
}

void number(SessionCore& core, ViewState& view, const Parameter& p) {
  // a drag field; Ctrl+click types a value, which the validator may refuse
  double v = p.value;
  const bool bounded = p.min < p.max;
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8);
  const std::string label = p.label + "##" + p.key;
  if (ImGui::DragScalar(label.c_str(), ImGuiDataType_Double, &v, static_cast<float>(p.speed),
                        bounded ? &p.min : nullptr, bounded ? &p.max : nullptr, "%.6g") &&
      v != p.value)
    core.edit(p.key, formatNumber(v));
  noteItem(view, p.key);
  ImGui::SameLine();
  ImGui::TextColored(kDim, "%s%s%s", p.unit.c_str(), p.unit.empty() || p.limit.empty() ? "" : ", ", p.limit.c_str());
  refusal(core, view, p.key);
}

void choice(SessionCore& core, ViewState& view, const Choice& c) {
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8);
  const std::string label = c.label + "##" + c.key;
  if (ImGui::BeginCombo(label.c_str(), c.options[c.current].c_str())) {
    for (size_t i = 0; i < c.options.size(); ++i)
      if (ImGui::Selectable(c.options[i].c_str(), static_cast<int>(i) == c.current))
        core.edit(c.key, "\"" + c.options[i] + "\"");
    ImGui::EndCombo();
  }
  noteItem(view, c.key);
  refusal(core, view, c.key);
}

// s, the time of the latest branch
double branchTime(const SessionCore& core) {
  return core.playback().timeline().sampleTime(core.segments().back().from);
}

}  // namespace

void drawScenePanel(SessionCore& core, ViewState& view) {
  const float s = ImGui::GetFontSize() / 15;
  placeWindow(view, -10 * s, 10 * s, 310 * s, ImGui::GetIO().DisplaySize.y - 20 * s);
  if (ImGui::Begin("Scene")) {
    ImGui::TextWrapped("%s", core.spec().title.c_str());
    // where an edit re-simulates from: t = 0 (default) or the state at the playhead (a branch)
    bool from_playhead = core.resimulateFromPlayhead();
    ImGui::TextUnformatted("an edit simulates again from");
    if (ImGui::RadioButton("t = 0", !from_playhead)) core.setResimulateFromPlayhead(false);
    noteItem(view, "resimulate.start");
    ImGui::SameLine();
    if (ImGui::RadioButton("the playhead", from_playhead)) core.setResimulateFromPlayhead(true);
    noteItem(view, "resimulate.playhead");
    if (core.segments().size() > 1)
      ImGui::TextColored(kDim, "branched at t = %s s", formatNumber(branchTime(core)).c_str());
    if (ImGui::Button("Undo all edits"))
      for (const std::string& o : core.edits().overrides()) core.unedit(o.substr(0, o.find('=')));
    const std::vector<Choice> choices = sceneChoices(core.spec());
    const std::vector<Parameter> params = sceneParameters(core.spec());
    std::string group;
    bool open = false;
    for (const Parameter& p : params) {
      if (p.group != group) {
        group = p.group;
        ImGui::SetNextItemOpen(true, ImGuiCond_FirstUseEver);
        open = ImGui::CollapsingHeader(group.c_str());
        if (open)
          for (const Choice& c : choices)
            if (c.group == group) choice(core, view, c);
      }
      if (open) number(core, view, p);
    }
  }
  ImGui::End();
}

}  // namespace ambient::viewer
