// The session: scene and edits, simulation thread, playhead, camera, panels, rendering.
#include "viewer/session.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "image/png.h"
#include "render/offscreen_renderer.h"
#include "render/ui_layer.h"
#include "study/parameters.h"
#include "viewer/imgui_lock.h"
#include "viewer/panels.h"
#include "viewer/parameters.h"
#include "viewer/ui_context.h"

namespace ambient::viewer {
namespace {

using Clock = std::chrono::steady_clock;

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

Session::Session(const SessionOptions& o)
    : doc_(std::make_shared<scene::SceneDocument>(o.scene, scene::SpecUse::Frames)), scene_path_(o.scene), edits_(o.sets), width_(o.width), height_(o.height),
      ui_scale_(o.ui_scale), export_dir_(o.export_dir), esc_quits_(o.esc_quits) {
  std::lock_guard lock(imguiLock());
  spec_ = doc_->spec(edits_.overrides());
  file_time_ = fileTime(scene_path_);
  worker_ = std::make_unique<SimWorker>(history_);
  ui_ = std::make_unique<UiContext>(ui_scale_);
  applySpec(spec_, true);
  const auto ejection = study::ejectionDefaults(spec_);
  perturb_.gamma = ejection[0];
  perturb_.alpha = ejection[1];
  playback_->setPlaying(o.playing);
  playback_->seek(o.at);
}

Session::~Session() {
  // the renderers and the ImGui context go under the lock (the export thread may be drawing)
  video_.cancel();
  sweep_.reset();
  std::lock_guard lock(imguiLock());
  still_renderer_.reset();
  releaseTarget();
  ui_.reset();
}

void Session::releaseTarget() {
  // GL objects go with their context current
  if (!target_) return;
  target_->bind();
  ui_layer_.reset();
  renderer_.reset();
  target_.reset();
}

void Session::applySpec(scene::SceneSpec spec, bool restart_simulation, const std::string& edited_key) {
  const Timeline before = Timeline::of(spec_);
  spec_ = std::move(spec);
  // a new timeline keeps the playhead where it was (clamped), speed and loop too
  const Playback old = playback_ ? *playback_ : Playback(Timeline::of(spec_), videoSeconds(spec_));
  playback_ = std::make_unique<Playback>(Timeline::of(spec_), videoSeconds(spec_));
  playback_->setPlaying(old.playing());
  playback_->setSpeed(old.speed());
  playback_->setLoop(old.loop());
  playback_->seek(old.time());
  picture_.reset();
  still_picture_.reset();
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

bool Session::branchSimulation(const std::string& key, const Timeline& before) {
  // the sample at the playhead (or the last one simulated, if the run is behind it) of the
  // current run, on an unchanged sample grid; the initial state only matters from t = 0
  if (!sameGrid(before, Timeline::of(spec_)) || setsInitialState(spec_, key)) return false;
  long at = -1;
  history_.read([&](const HistoryData& h) {
    if (h.status.generation != generation_ || h.status.branch_refused) return;
    at = std::min(playback_->sampleIndex(h.status.samples), h.status.samples - 1);
  });
  if (at <= 0) return false;
  // latest edit wins: the parameters of later branches go with the samples they made
  while (!segments_.empty() && segments_.back().from >= at) segments_.pop_back();
  if (segments_.empty()) return false;
  segments_.push_back(RunSegment{spec_, at});
  worker_->branch(segments_, ++generation_, at + 1);
  return true;
}

std::optional<std::string> Session::edit(const std::string& key, const std::string& value) {
  // the validator decides; a refusal (of any kind) is kept for the panel
  Edits next = edits_;
  next.set(key, value);
  const std::optional<std::string> refused = applyEdits(std::move(next), key, Edits::affectsSimulation(key));
  if (refused) refusals_.set(key, *refused);
  else refusals_.erase(key);
  return refused;
}

std::optional<std::string> Session::unedit(const std::string& key) {
  if (!edits_.has(key)) return std::nullopt;
  Edits next = edits_;
  next.erase(key);
  const std::optional<std::string> refused = applyEdits(std::move(next), key, Edits::affectsSimulation(key));
  if (refused) refusals_.set(key, *refused);
  else refusals_.erase(key);
  return refused;
}

std::optional<std::string> Session::applyEdits(Edits next, const std::string& key, bool restart_simulation) {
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

void Session::commit(std::shared_ptr<const scene::SceneDocument> doc, Edits edits, scene::SceneSpec spec,
                     const std::string& key, bool restart_simulation) {
  std::shared_ptr<const scene::SceneDocument> last_doc = doc_;
  Edits last_edits = edits_;
  scene::SceneSpec last_spec = spec_;
  try {
    doc_ = std::move(doc);
    edits_ = std::move(edits);
    applySpec(std::move(spec), restart_simulation, key);
    // the picture now, so that a scene it cannot draw fails here and not in every render()
    picture_ = makePicture(spec_, width_, height_);
  } catch (...) {
    doc_ = std::move(last_doc);
    edits_ = std::move(last_edits);
    applySpec(std::move(last_spec), true);
    throw;
  }
}

bool Session::waitForSimulation(double timeout_s) const { return history_.waitForComplete(generation_, timeout_s); }

bool Session::waitForPlayhead(double timeout_s) const {
  const long k = static_cast<long>(std::floor(playback_->time() / playback_->timeline().sampleInterval() + 1e-6));
  return history_.waitForSample(generation_, k, timeout_s);
}

void Session::tick(double wall_s) {
  pending_wall_s_ += wall_s;
  since_file_check_ += wall_s;
  if (since_file_check_ >= 0.5) reloadIfChanged();
  playback_->advance(wall_s, history_.status().samples);
  if (drag_) perturbTick();
}

bool Session::reloadIfChanged() {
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

Session::RenderStamp Session::stampNow() const {
  // anything that can change the picture or the panels since the last frame
  const HistoryStatus st = history_.status();
  const auto v = video_.progress();
  return RenderStamp{events_, reloads_, generation_, st.samples, st.complete, playback_->time(),
                     playback_->playing(), v.running, v.done, width_, height_};
}

bool Session::needsRender() const { return settle_ > 0 || !(stampNow() == stamp_); }

// --- input

void Session::handle(const InputEvent& event) {
  ++events_;
  if (const auto* r = std::get_if<Resize>(&event)) {
    width_ = std::max(16, r->width);
    height_ = std::max(16, r->height);
    ui_scale_ = r->ui_scale > 0 ? r->ui_scale : 1;
    return;
  }
  // panels first; what they do not take goes to the camera and the shortcuts
  std::lock_guard lock(imguiLock());
  ui_->handle(event);
  if (const auto* k = std::get_if<KeyEvent>(&event)) {
    if (k->down && (!ui_->wantsKeyboard() || ui_->releasedSinceFrame())) shortcut(k->key);
    return;
  }
  mouseOnScene(event);
}

void Session::shortcut(Key key) {
  switch (key) {
    case Key::Space: playback_->toggle(); break;
    case Key::Right: playback_->step(1); break;
    case Key::Left: playback_->step(-1); break;
    case Key::Home:
    case Key::R: playback_->restart(); break;
    case Key::End: playback_->seek(playback_->timeline().t_end); break;
    case Key::L: playback_->setLoop(!playback_->loop()); break;
    case Key::F: fit(); break;
    case Key::P: perturb_.on = !perturb_.on; break;
    case Key::E: fireEjection(); break;
    case Key::H:
    case Key::F1: panels_.help = !panels_.help; break;
    case Key::Tab: panels_.all = !panels_.all; break;
    case Key::Escape: quit_ = esc_quits_; break;
    default: break;
  }
}

void Session::mouseOnScene(const InputEvent& event) {
  // left drag pans (perturbs, in perturb mode), the wheel zooms about the cursor, unless a
  // panel has the mouse
  if (const auto* m = std::get_if<MouseMove>(&event)) {
    if (dragging_scene_) pan(m->x - mouse_x_, m->y - mouse_y_);
    mouse_x_ = m->x;
    mouse_y_ = m->y;
    if (drag_)
      if (const auto p = viewPoint(mouse_x_, mouse_y_)) drag_->x = (*p)[0], drag_->y = (*p)[1];
  } else if (const auto* b = std::get_if<MouseButton>(&event)) {
    if (b->button == 0 && !b->down && (drag_ || fluid_press_)) perturbRelease();
    if (b->button == 0 && b->down && !ui_->wantsMouse() && perturb_.on && perturbPress()) return;
    if (b->button == 0) dragging_scene_ = b->down && !ui_->wantsMouse();
  } else if (const auto* w = std::get_if<Wheel>(&event)) {
    if (!ui_->wantsMouse() && w->dy != 0) zoom(mouse_x_, mouse_y_, std::pow(1.15, w->dy));
  }
}

// --- camera

std::optional<CameraView> Session::camera() const {
  if (last_frame_.panels.empty()) return std::nullopt;
  return cameraOf(last_frame_.panels.front());
}

void Session::setCamera(const CameraView& c) {
  // a camera the scene refuses (beyond the bounds of view.center, view.span) stays unchanged
  Edits next = edits_;
  for (const auto& [key, value] : cameraKeys(c)) next.set(key, value);
  (void)applyEdits(std::move(next), "view.camera", false);
}

std::optional<CameraView> Session::currentCamera() const {
  // a fixed camera from the edits is ahead of the last frame (several drags between frames)
  if (last_frame_.panels.empty()) return std::nullopt;
  const scene::ViewSpec& v = spec_.view;
  if (v.camera.mode == scene::CameraMode::Fixed && v.camera.span > 0)
    return CameraView{v.camera.center_x, v.camera.center_y, v.camera.span};
  return cameraOf(last_frame_.panels.front());
}

void Session::pan(float dx, float dy) {
  const auto c = currentCamera();
  if (!c || (dx == 0 && dy == 0)) return;
  setCamera(panned(*c, last_frame_.panels.front(), dx, dy));
}

void Session::zoom(float x, float y, double factor) {
  const auto c = currentCamera();
  if (!c) return;
  setCamera(zoomed(*c, last_frame_.panels.front(), x, y, factor));
}

void Session::fit() {
  Edits next = edits_;
  next.erase("view.center");
  next.erase("view.span");
  next.set("view.camera", "\"fit\"");
  if (const auto refused = applyEdits(std::move(next), "view.camera", false)) message_ = *refused;
}

// --- rendering

std::optional<std::array<float, 4>> Session::widget(const std::string& key) const {
  auto it = widgets_.find(key);
  if (it == widgets_.end()) return std::nullopt;
  return it->second;
}

void Session::setPlotRect(const std::array<float, 4>& window, const std::array<float, 4>& plot) {
  plot_window_ = window;
  plot_rect_ = plot;
}

void Session::ensureRenderer() {
  // a new scale: new fonts, so a new ImGui context and its backend
  if (target_ && renderer_scale_ != ui_scale_) {
    target_->bind();
    ui_layer_.reset();
    ui_ = std::make_unique<UiContext>(ui_scale_);
    ui_layer_ = std::make_unique<render::UiLayer>(ui_->context());
    relayout_ = true;
  }
  renderer_scale_ = ui_scale_;
  if (!target_) {
    target_ = std::make_unique<render::OffscreenTarget>(render::OffscreenOptions{width_, height_});
    renderer_ = std::make_unique<render::Renderer>();
    ui_layer_ = std::make_unique<render::UiLayer>(ui_->context());
    relayout_ = true;
    picture_.reset();
    return;
  }
  // a new size: the same context and renderer, new framebuffers
  if (target_->width() != width_ || target_->height() != height_) {
    target_->resize(width_, height_);
    relayout_ = true;
    picture_.reset();
  }
}

viz::Frame Session::pictureFrame(Picture& picture, long& shown) {
  // the sample at the playhead of the current generation; until it exists, the last picture
  std::optional<viz::Frame> frame;
  history_.read([&](const HistoryData& h) {
    if (h.status.generation != generation_) return;
    const long k = playback_->sampleIndex(h.status.samples);
    const long want = static_cast<long>(std::floor(playback_->time() / playback_->timeline().sampleInterval() + 1e-6));
    if (k < 0 || (k < want && !h.status.complete)) return;
    frame = picture.frame(h.samples, k);
    shown = k;
  });
  if (!frame) return {};
  return std::move(*frame);
}

const image::Image& Session::render() {
  const auto t0 = Clock::now();
  std::lock_guard lock(imguiLock());
  // a branch the system could not continue was simulated from t = 0 with the last parameters
  if (segments_.size() > 1 && history_.status().branch_refused) {
    segments_ = {RunSegment{segments_.back().spec, 0}};
    message_ = "this system cannot continue from the playhead: simulated again from t = 0";
  }
  ensureRenderer();
  if (!picture_) picture_ = makePicture(spec_, width_, height_);

  // the panels (they may edit the scene, so the picture is built after them)
  ui_->newFrame(width_, height_, pending_wall_s_ > 0 ? pending_wall_s_ : 1.0 / 60);
  pending_wall_s_ = 0;
  widgets_.clear();
  plot_window_.reset();
  plot_rect_.reset();
  sweep_window_.reset();
  sweep_rect_.reset();
  if (panels_.all) drawPanels(*this);
  ui_->endFrame();
  relayout_ = false;
  if (!picture_) picture_ = makePicture(spec_, width_, height_);

  long shown = -1;
  viz::Frame frame = pictureFrame(*picture_, shown);
  if (!frame.panels.empty()) {
    last_frame_ = frame;
    shown_sample_ = shown;
    shown_generation_ = generation_;
  } else if (last_frame_.width == width_ && last_frame_.height == height_) {
    frame = last_frame_;
  } else {
    frame.width = width_;
    frame.height = height_;
  }
  addPlot(frame);
  addSweepPlot(frame);
  addPerturbation(frame);
  // the picture, the panels over it in the same framebuffer, then the read back
  renderer_->draw(frame, *target_);
  target_->bind();
  ui_layer_->draw();
  if (image_.width != width_ || image_.height != height_) image_ = image::Image(width_, height_);
  target_->readPixels(image_.rgba.data());
  const RenderStamp now = stampNow();
  // a few more frames after a change: ImGui settles some interactions over two or three frames
  settle_ = now == stamp_ ? std::max(0, settle_ - 1) : 3;
  stamp_ = now;
  render_ms_ = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  return image_;
}

// --- export

image::Image Session::sceneFrame() {
  std::lock_guard lock(imguiLock());
  const int w = spec_.render.width, h = spec_.render.height;
  if (!still_picture_ || still_picture_->width() != w || still_picture_->height() != h) {
    still_picture_ = makePicture(spec_, w, h);
    still_renderer_.reset();  // a new size or msaa
  }
  if (!still_renderer_) still_renderer_ = std::make_unique<render::OffscreenRenderer>(render::RenderOptions{w, h, spec_.render.msaa});
  long shown = -1;
  waitForPlayhead(60);
  const viz::Frame frame = pictureFrame(*still_picture_, shown);
  if (frame.panels.empty()) throw render::RenderError("the simulation has not reached the playhead yet");
  return still_renderer_->draw(frame);
}

void Session::savePng(const std::string& path) { image::writePng(sceneFrame(), path); }

std::string Session::sceneText() const {
  // the edits, the camera, and the playhead as the still's time ([render] at)
  std::vector<std::string> sets = edits_.with("render.at", formatNumber(playback_->time()));
  // the original's file name only: a saved scene may be downloaded by a page of `serve`, and
  // the directories above it are none of the page's business
  std::string head = "# saved by ambient view from " + std::filesystem::path(scene_path_).filename().string() + "\n";
  for (const std::string& o : sets) head += "#   --set " + o + "\n";
  // after a branch the file holds the latest parameters from t = 0, which is not the run shown
  if (segments_.size() > 1) {
    const Timeline& tl = playback_->timeline();
    head += "# note: the view re-simulated from the state at t =";
    for (size_t i = 1; i < segments_.size(); ++i) head += " " + formatNumber(tl.sampleTime(segments_[i].from)) + " s";
    head += " with edited parameters (a branch);\n# this file simulates the latest parameters from t = 0, so its frames differ from the view's\n";
  }
  return head + doc_->text(sets);
}

void Session::saveScene(const std::string& path) const {
  const std::string text = sceneText();
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path);
}

std::string Session::exportPath(const std::string& extension) const {
  std::string stem = export_stem_.data();
  const size_t slash = stem.find_last_of('/');
  if (slash != std::string::npos) stem = stem.substr(slash + 1);
  stem.erase(0, stem.find_first_not_of('.'));
  if (stem.empty()) stem = "ambient_view";
  return export_dir_.empty() ? stem + extension : (std::filesystem::path(export_dir_) / (stem + extension)).string();
}

void Session::startVideo(const std::string& path) {
  message_ = video_.start(spec_, path) ? "rendering " + path : "a video export is already running";
}

}  // namespace ambient::viewer
