// The session core's exports: the scene text (edits, camera, playhead), the export file names,
// and the requests the view carries out with GL (PNG, MP4).
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "viewer/parameters.h"
#include "viewer/session_core.h"

namespace ambient::viewer {

std::string SessionCore::sceneText() const {
  // the edits, the camera, and the playhead as the still's time ([render] at), written into the
  // user's own text (scene_text_edit.h)
  std::vector<std::string> sets = edits_.with("render.at", formatNumber(playback_->time()));
  // a pan left a centre behind; once the camera is not fixed again it means nothing
  if (spec_.view.camera.mode != scene::CameraMode::Fixed)
    sets.erase(std::remove_if(sets.begin(), sets.end(), [](const std::string& o) { return o.rfind("view.center=", 0) == 0; }),
               sets.end());
  // one header line: who saved it from which original (its file name only: a saved scene may be
  // downloaded by a page of `serve`, and the directories above it are none of the page's
  // business), and what was changed; the values themselves are in place below
  std::vector<std::string> keys;
  int events = 0;
  for (const std::string& o : sets) {
    const std::string key = o.substr(0, o.find('='));
    if (!key.empty() && key.back() == '+') ++events;
    else if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
  }
  std::string head = "# saved by " + front_end_ + " from " + std::filesystem::path(scene_path_).filename().string() +
                     "; changed:";
  for (const std::string& k : keys) head += " " + k;
  if (events > 0) head += " (and " + std::to_string(events) + " [[event]] tables added at the end)";
  head += "\n";
  // after a branch the file holds the latest parameters from t = 0, which is not the run shown
  if (segments_.size() > 1) {
    const Timeline& tl = playback_->timeline();
    head += "# note: the view re-simulated from the state at t =";
    for (size_t i = 1; i < segments_.size(); ++i) head += " " + formatNumber(tl.sampleTime(segments_[i].from)) + " s";
    head += " with edited parameters (a branch);\n# this file simulates the latest parameters from t = 0, so its frames differ from the view's\n";
  }
  return head + doc_->text(sets);
}

void SessionCore::saveScene(const std::string& path) const {
  const std::string text = sceneText();
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path);
}

std::string SessionCore::exportPath(const std::string& extension) const {
  std::string stem = export_stem_.data();
  const size_t slash = stem.find_last_of('/');
  if (slash != std::string::npos) stem = stem.substr(slash + 1);
  stem.erase(0, stem.find_first_not_of('.'));
  if (stem.empty()) stem = "ambient_view";
  return export_dir_.empty() ? stem + extension : (std::filesystem::path(export_dir_) / (stem + extension)).string();
}

void SessionCore::requestExport(ExportKind kind) {
  // the scene needs no GL: written now; the others go to the view
  if (kind != ExportKind::Scene) {
    exports_.push_back({kind, exportPath(kind == ExportKind::Png ? ".png" : ".mp4")});
    return;
  }
  const std::string path = exportPath(".toml");
  try {
    saveScene(path);
    message_ = "wrote " + path;
  } catch (const std::exception& e) {
    message_ = e.what();
  }
}

std::vector<ExportRequest> SessionCore::takeExportRequests() { return std::exchange(exports_, {}); }

}  // namespace ambient::viewer
