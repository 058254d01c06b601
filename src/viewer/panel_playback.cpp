// Playback: play/pause, steps, speed, loop, the timeline; and the export buttons.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "viewer/panel_layout.h"
#include "viewer/panels.h"
#include "viewer/video_export.h"

namespace ambient::viewer {
namespace {

void transport(SessionCore& core, ViewState& view, Playback& pb) {
  if (ImGui::Button(pb.playing() ? "Pause" : "Play")) pb.toggle();
  noteItem(view, "play");
  ImGui::SameLine();
  if (ImGui::Button("|<")) pb.restart();
  ImGui::SameLine();
  if (ImGui::Button("<")) pb.step(-1);
  ImGui::SameLine();
  if (ImGui::Button(">")) pb.step(1);
  ImGui::SameLine();
  bool loop = pb.loop();
  if (ImGui::Checkbox("loop", &loop)) pb.setLoop(loop);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 10);
  float speed = static_cast<float>(pb.speed());
  if (ImGui::SliderFloat("speed", &speed, 0.1f, 10.0f, "%.2fx", ImGuiSliderFlags_Logarithmic)) pb.setSpeed(speed);
  noteItem(view, "speed");
}

void timeline(SessionCore& core, ViewState& view, Playback& pb) {
  // scrubbing seeks; the history makes going back instant
  const HistoryStatus st = core.status();
  float t = static_cast<float>(pb.time());
  ImGui::SetNextItemWidth(-1);
  if (ImGui::SliderFloat("##timeline", &t, 0.0f, static_cast<float>(pb.timeline().t_end), "t = %.3f s")) pb.seek(t);
  noteItem(view, "timeline");
  const double rtf = pb.playing() ? pb.speed() * pb.pace() : 0;
  ImGui::Text("t = %.3f s   frame %d / %d   %.2fx real time   simulated to %.2f s%s", pb.time(), pb.frameIndex(),
              pb.timeline().frames - 1, rtf, st.simulated_t, st.complete ? "" : " (running)");
}

void exportRow(SessionCore& core, ViewState& view) {
  // files in the export directory (view: the working directory), named by the stem field
  auto& buffer = core.exportStem();
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 10);
  ImGui::InputText("##stem", buffer.data(), buffer.size());
  noteItem(view, "export.stem");
  ImGui::SameLine();
  if (ImGui::Button("Save PNG")) core.requestExport(ExportKind::Png);
  ImGui::SameLine();
  if (ImGui::Button("Save as scene")) core.requestExport(ExportKind::Scene);
  ImGui::SameLine();
  const VideoProgress v = view.video->progress();
  if (v.running) {
    if (ImGui::Button("Cancel MP4")) view.video->cancel();
    ImGui::SameLine();
    ImGui::ProgressBar(v.total > 0 ? float(v.done) / float(v.total) : 0.0f, ImVec2(ImGui::GetFontSize() * 8, 0));
  } else if (ImGui::Button("Render MP4")) {
    core.requestExport(ExportKind::Video);
  }
  noteItem(view, "export.mp4");
  const std::string msg = v.result.empty() ? core.message() : v.result;
  if (!msg.empty()) {
    ImGui::SameLine();
    ImGui::TextUnformatted(msg.c_str());
  }
}

// What went wrong (the run's error, a scene file that did not reload), in full: red text wrapped
// at the Playback panel's width in a box against it, above when the panel is in the lower half
// of the image, else below, so the panel's rows (the export row among them) keep their place.
void drawProblems(SessionCore& core, ViewState& view, ImVec2 panel_pos, ImVec2 panel_size) {
  const HistoryStatus st = core.status();
  if (st.error.empty() && core.reloadError().empty() && st.dropped == 0) return;
  const float gap = ImGui::GetFontSize() / 3;
  const bool above = panel_pos.y > 0.5f * ImGui::GetIO().DisplaySize.y;
  const ImVec2 at(panel_pos.x, above ? panel_pos.y - gap : panel_pos.y + panel_size.y + gap);
  ImGui::SetNextWindowPos(at, ImGuiCond_Always, ImVec2(0, above ? 1 : 0));
  ImGui::SetNextWindowSize(ImVec2(panel_size.x, 0), ImGuiCond_Always);  // 0: as high as the text
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                 ImGuiWindowFlags_NoNav;
  if (ImGui::Begin("##problems", nullptr, flags)) {
    noteWindow(view, "window.problems");
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.4f, 0.3f, 1));
    if (!st.error.empty()) ImGui::TextWrapped("%s", st.error.c_str());
    if (st.dropped > 0) {
      ImGui::TextWrapped("the history is full (%.0f MiB): the first %ld samples were dropped", core.history().capBytes() / 1048576.0,
                         st.dropped);
      noteItem(view, "history.dropped");
    }
    if (!core.reloadError().empty()) {
      ImGui::TextWrapped("reload failed, the last good scene stays: %s", core.reloadError().c_str());
      noteItem(view, "reload.error");
    }
    ImGui::PopStyleColor();
  }
  ImGui::End();
}

}  // namespace

void drawPlaybackPanel(SessionCore& core, ViewState& view) {
  const float s = ImGui::GetFontSize() / 15;
  const float w = ImGui::GetIO().DisplaySize.x - 650 * s;
  placeWindow(view, 320 * s, -10 * s, std::max(w, 400 * s), 128 * s);
  const bool open = ImGui::Begin("Playback");
  noteWindow(view, "window.playback");
  const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
  if (open) {
    Playback& pb = core.playback();
    transport(core, view, pb);
    timeline(core, view, pb);
    exportRow(core, view);
  }
  ImGui::End();
  drawProblems(core, view, pos, size);
}

}  // namespace ambient::viewer
