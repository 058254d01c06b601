// The session's core: scene and edits, the simulation thread and its branches, time, reload.
#include "viewer/session_core.h"

#include <algorithm>
#include <cmath>

#include "study/parameters.h"
#include "viewer/parameters.h"

namespace ambient::viewer {
namespace {

std::filesystem::file_time_type fileTime(const std::string& path) {
  std::error_code ec;
  const auto t = std::filesystem::last_write_time(path, ec);
  return ec ? std::filesystem::file_time_type() : t;
}

double videoSeconds(const scene::SceneSpec& s) {
  return s.render.duration > 0 ? s.render.duration : s.simulate.t_end;
}

bool sameGrid(const Timeline& a, const Timeline& b) {
  return a.t_end == b.t_end && a.frames == b.frames && a.substeps == b.substeps;
}

}  // namespace

SessionCore::SessionCore(const SessionOptions& o)
    : doc_(std::make_shared<scene::SceneDocument>(o.scene, scene::SpecUse::Frames)), scene_path_(o.scene), edits_(o.sets),
      history_(o.history_bytes), picture_width_(o.width), picture_height_(o.height), export_dir_(o.export_dir),
      esc_quits_(o.esc_quits), front_end_(o.front_end) {
  spec_ = doc_->spec(edits_.overrides());
  file_time_ = fileTime(scene_path_);
  worker_ = std::make_unique<SimWorker>(history_);
  applySpec(spec_, true);
  const auto ejection = study::ejectionDefaults(spec_);
  perturb_.gamma = ejection[0];
  perturb_.alpha = ejection[1];
  playback_->setPlaying(o.playing);
  playback_->seek(o.at);
}

void SessionCore::applySpec(scene::SceneSpec spec, bool restart_simulation, const std::string& edited_key) {
  const Timeline before = Timeline::of(spec_);
  spec_ = std::move(spec);
  ++spec_version_;
  // a new timeline keeps the playhead where it was (clamped), speed and loop too
  const Playback old = playback_ ? *playback_ : Playback(Timeline::of(spec_), videoSeconds(spec_));
  playback_ = std::make_unique<Playback>(Timeline::of(spec_), videoSeconds(spec_));
  playback_->setPlaying(old.playing());
  playback_->setSpeed(old.speed());
  playback_->setLoop(old.loop());
  playback_->seek(old.time());
  picture_.picture.reset();
  still_.picture.reset();
  columns_ = diagnosticColumns(spec_);
  // the plotted column: the one the system names, by default
  if (plot_column_ <= 0 || plot_column_ >= static_cast<int>(columns_.size())) {
    const auto it = std::find(columns_.begin(), columns_.end(), study::defaultPlotColumn(spec_));
    plot_column_ = it == columns_.end() ? 1 : static_cast<int>(it - columns_.begin());
  }
  updateSweep();
  if (!restart_simulation) return;
  if (from_playhead_ && !edited_key.empty() && branchSimulation(edited_key, before)) return;
  segments_ = {RunSegment{spec_, 0}};
  worker_->start(spec_, ++generation_);
}

bool SessionCore::branchSimulation(const std::string& key, const Timeline& before) {
  // the sample at the playhead (or the last one simulated, if the run is behind it) of the
  // current run, on an unchanged sample grid; the initial state only matters from t = 0, and
  // a playhead before the samples the cap dropped has no state to go on from
  if (!sameGrid(before, Timeline::of(spec_)) || setsInitialState(spec_, key)) return false;
  long at = -1;
  history_.read([&](const HistoryData& h) {
    if (h.status.generation != generation_ || h.status.branch_refused) return;
    at = std::min(playback_->sampleIndex(h.status.samples), h.status.samples - 1);
    if (at < h.status.dropped) at = -1;
  });
  if (at <= 0) return false;
  // latest edit wins: the parameters of later branches go with the samples they made
  while (!segments_.empty() && segments_.back().from >= at) segments_.pop_back();
  if (segments_.empty()) return false;
  segments_.push_back(RunSegment{spec_, at});
  worker_->branch(segments_, ++generation_, at + 1);
  return true;
}

std::optional<std::string> SessionCore::refusedUnlessTaken(const std::string& key, std::optional<std::string> refused) {
  // a refusal (of any kind) is kept for the panel
  if (refused) refusals_.set(key, *refused);
  else refusals_.erase(key);
  return refused;
}

std::optional<std::string> SessionCore::edit(const std::string& key, const std::string& value) {
  Edits next = edits_;
  next.set(key, value);
  return refusedUnlessTaken(key, applyEdits(std::move(next), key, Edits::affectsSimulation(key)));
}

std::optional<std::string> SessionCore::unedit(const std::string& key) {
  if (!edits_.has(key)) return std::nullopt;
  Edits next = edits_;
  next.erase(key);
  return refusedUnlessTaken(key, applyEdits(std::move(next), key, Edits::affectsSimulation(key)));
}

std::optional<std::string> SessionCore::applyEdits(Edits next, const std::string& key, bool restart_simulation) {
  // the validator first (it throws SceneError; a bug anywhere below it, anything), then the
  // session takes the scene
  try {
    scene::SceneSpec candidate = doc_->spec(next.overrides());
    commit(doc_, std::move(next), std::move(candidate), key, restart_simulation);
  } catch (const std::exception& e) {
    return std::string(e.what());
  }
  return std::nullopt;
}

void SessionCore::commit(std::shared_ptr<const scene::SceneDocument> doc, Edits edits, scene::SceneSpec spec,
                         const std::string& key, bool restart_simulation) {
  std::shared_ptr<const scene::SceneDocument> last_doc = doc_;
  Edits last_edits = edits_;
  scene::SceneSpec last_spec = spec_;
  try {
    doc_ = std::move(doc);
    edits_ = std::move(edits);
    applySpec(std::move(spec), restart_simulation, key);
    // the picture now, so that a scene it cannot draw fails here and not in every frame
    preparePicture(picture_width_, picture_height_);
  } catch (...) {
    doc_ = std::move(last_doc);
    edits_ = std::move(last_edits);
    applySpec(std::move(last_spec), true);
    throw;
  }
}

bool SessionCore::waitForSimulation(double timeout_s) const { return history_.waitForComplete(generation_, timeout_s); }

bool SessionCore::waitForPlayhead(double timeout_s) const {
  const long k = static_cast<long>(std::floor(playback_->time() / playback_->timeline().sampleInterval() + 1e-6));
  return history_.waitForSample(generation_, k, timeout_s);
}

void SessionCore::tick(double wall_s) {
  since_file_check_ += wall_s;
  if (since_file_check_ >= 0.5) reloadIfChanged();
  playback_->advance(wall_s, history_.status().samples);
  if (drag_) perturbTick();
}

void SessionCore::beginFrame() {
  // a branch the system could not continue was simulated from t = 0 with the last parameters
  if (segments_.size() > 1 && history_.status().branch_refused) {
    segments_ = {RunSegment{segments_.back().spec, 0}};
    message_ = "this system cannot continue from the playhead: simulated again from t = 0";
  }
}

bool SessionCore::reloadIfChanged() {
  // the scene file changed on disk: load it with the edits (the camera among them); a broken
  // file leaves the last good scene running and says why
  since_file_check_ = 0;
  const auto t = fileTime(scene_path_);
  if (t == file_time_) return false;
  file_time_ = t;
  ++reloads_;  // news for the panels, paused or not (needsRender)
  try {
    auto doc = std::make_shared<scene::SceneDocument>(scene_path_, scene::SpecUse::Frames);
    scene::SceneSpec spec = doc->spec(edits_.overrides());
    commit(std::move(doc), edits_, std::move(spec), "", true);
    reload_error_.clear();
    message_ = "reloaded " + scene_path_;
  } catch (const std::exception& e) {
    reload_error_ = e.what();
    message_.clear();  // no longer "reloaded"
  }
  return true;
}

}  // namespace ambient::viewer
