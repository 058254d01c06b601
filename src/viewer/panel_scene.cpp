// Scene: every parameter with its unit and the validator's limit; refusals shown in place.
#include "viewer/panel_layout.h"
#include "viewer/panels.h"
#include "viewer/parameters.h"

namespace ambient::viewer {
namespace {

const ImVec4 kRefused(1.0f, 0.45f, 0.35f, 1.0f);
const ImVec4 kDim(0.65f, 0.65f, 0.65f, 1.0f);

void refusal(Session& session, const std::string& key) {
  auto it = session.refusals().find(key);
  if (it == session.refusals().end()) return;
  ImGui::PushTextWrapPos(0);
  ImGui::TextColored(kRefused, "refused: %s", it->second.c_str());
  ImGui::PopTextWrapPos();
}

void number(Session& session, const Parameter& p) {
  // a drag field; Ctrl+click types a value, which the validator may refuse
  double v = p.value;
  const bool bounded = p.min < p.max;
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8);
  const std::string label = p.label + "##" + p.key;
  if (ImGui::DragScalar(label.c_str(), ImGuiDataType_Double, &v, static_cast<float>(p.speed),
                        bounded ? &p.min : nullptr, bounded ? &p.max : nullptr, "%.6g") &&
      v != p.value)
    session.edit(p.key, formatNumber(v));
  noteItem(session, p.key);
  ImGui::SameLine();
  ImGui::TextColored(kDim, "%s%s%s", p.unit.c_str(), p.unit.empty() || p.limit.empty() ? "" : ", ", p.limit.c_str());
  refusal(session, p.key);
}

void choice(Session& session, const Choice& c) {
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8);
  const std::string label = c.label + "##" + c.key;
  if (ImGui::BeginCombo(label.c_str(), c.options[c.current].c_str())) {
    for (size_t i = 0; i < c.options.size(); ++i)
      if (ImGui::Selectable(c.options[i].c_str(), static_cast<int>(i) == c.current))
        session.edit(c.key, "\"" + c.options[i] + "\"");
    ImGui::EndCombo();
  }
  noteItem(session, c.key);
  refusal(session, c.key);
}

// s, the time of the latest branch
double branchTime(const Session& session) {
  return session.playback().timeline().sampleTime(session.segments().back().from);
}

}  // namespace

void drawScenePanel(Session& session) {
  const float s = ImGui::GetFontSize() / 15;
  placeWindow(session, -10 * s, 10 * s, 310 * s, ImGui::GetIO().DisplaySize.y - 20 * s);
  if (ImGui::Begin("Scene")) {
    ImGui::TextWrapped("%s", session.spec().title.c_str());
    // where an edit re-simulates from: t = 0 (default) or the state at the playhead (a branch)
    bool from_playhead = session.resimulateFromPlayhead();
    ImGui::TextUnformatted("an edit simulates again from");
    if (ImGui::RadioButton("t = 0", !from_playhead)) session.setResimulateFromPlayhead(false);
    noteItem(session, "resimulate.start");
    ImGui::SameLine();
    if (ImGui::RadioButton("the playhead", from_playhead)) session.setResimulateFromPlayhead(true);
    noteItem(session, "resimulate.playhead");
    if (session.segments().size() > 1)
      ImGui::TextColored(kDim, "branched at t = %s s", formatNumber(branchTime(session)).c_str());
    if (ImGui::Button("Undo all edits"))
      for (const std::string& o : session.edits().overrides()) session.unedit(o.substr(0, o.find('=')));
    const std::vector<Choice> choices = sceneChoices(session.spec());
    const std::vector<Parameter> params = sceneParameters(session.spec());
    std::string group;
    bool open = false;
    for (const Parameter& p : params) {
      if (p.group != group) {
        group = p.group;
        ImGui::SetNextItemOpen(true, ImGuiCond_FirstUseEver);
        open = ImGui::CollapsingHeader(group.c_str());
        if (open)
          for (const Choice& c : choices)
            if (c.group == group) choice(session, c);
      }
      if (open) number(session, p);
    }
  }
  ImGui::End();
}

}  // namespace ambient::viewer
