// The session's view: input through the panels to the core, the picture with the panels over
// it, the exports that need GL.
#include "viewer/session.h"

#include <algorithm>
#include <chrono>

#include "image/png.h"
#include "render/offscreen_renderer.h"
#include "render/ui_layer.h"
#include "render/imgui_lock.h"
#include "viewer/panels.h"
#include "viewer/picture_overlays.h"
#include "viewer/ui_context.h"

namespace ambient::viewer {
namespace {
using Clock = std::chrono::steady_clock;
}  // namespace

Session::Session(const SessionOptions& o) : core_(o), width_(o.width), height_(o.height) {
  std::lock_guard lock(render::imguiLock());
  view_.ui_scale = o.ui_scale;
  view_.esc_quits = o.esc_quits;
  view_.video = &video_;
  ui_ = std::make_unique<UiContext>(view_.ui_scale);
}

Session::~Session() {
  // the renderers and the ImGui context go under the lock (the export thread may be drawing)
  video_.cancel();
  std::lock_guard lock(render::imguiLock());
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

void Session::tick(double wall_s) {
  pending_wall_s_ += wall_s;
  core_.tick(wall_s);
}

Session::RenderStamp Session::stampNow() const {
  // anything that can change the picture or the panels since the last frame
  const HistoryStatus st = core_.status();
  const auto v = video_.progress();
  return RenderStamp{events_, core_.reloads(), core_.generation(), st.samples, st.complete, core_.playback().time(),
                     core_.playback().playing(), v.running, v.done, width_, height_};
}

bool Session::needsRender() const { return settle_ > 0 || !(stampNow() == stamp_); }

std::optional<std::array<float, 4>> Session::widget(const std::string& key) const {
  auto it = view_.widgets.find(key);
  if (it == view_.widgets.end()) return std::nullopt;
  return it->second;
}

// --- input

void Session::handle(const InputEvent& event) {
  ++events_;
  if (const auto* r = std::get_if<Resize>(&event)) {
    width_ = std::max(16, r->width);
    height_ = std::max(16, r->height);
    view_.ui_scale = r->ui_scale > 0 ? r->ui_scale : 1;
    return;
  }
  // panels first; what they do not take goes to the core (camera, perturbation, shortcuts)
  std::lock_guard lock(render::imguiLock());
  ui_->handle(event);
  if (const auto* k = std::get_if<KeyEvent>(&event)) {
    if (k->down && (!ui_->wantsKeyboard() || ui_->releasedSinceFrame())) shortcut(k->key);
    return;
  }
  core_.pointer(event, ui_->wantsMouse());
}

void Session::shortcut(Key key) {
  // the panels' own keys; the rest are the core's
  switch (key) {
    case Key::H:
    case Key::F1: view_.panels.help = !view_.panels.help; break;
    case Key::Tab: view_.panels.all = !view_.panels.all; break;
    default: core_.shortcut(key); break;
  }
}

// --- rendering

void Session::ensureRenderer() {
  // a new scale: new fonts, so a new ImGui context and its backend
  if (target_ && renderer_scale_ != view_.ui_scale) {
    target_->bind();
    ui_layer_.reset();
    ui_ = std::make_unique<UiContext>(view_.ui_scale);
    ui_layer_ = std::make_unique<render::UiLayer>(ui_->context());
    view_.relayout = true;
  }
  renderer_scale_ = view_.ui_scale;
  if (!target_) {
    target_ = std::make_unique<render::OffscreenTarget>(render::OffscreenOptions{width_, height_});
    renderer_ = std::make_unique<render::Renderer>();
    ui_layer_ = std::make_unique<render::UiLayer>(ui_->context());
    view_.relayout = true;
    core_.resetPictures();
    return;
  }
  // a new size: the same context and renderer, new framebuffers
  if (target_->width() != width_ || target_->height() != height_) {
    target_->resize(width_, height_);
    view_.relayout = true;
    core_.resetPictures();
  }
}

void Session::carryOutExports() {
  // what the panels asked for this frame, each with its result as the message
  for (const ExportRequest& r : core_.takeExportRequests()) {
    if (r.kind == ExportKind::Video) {
      startVideo(r.path);
      continue;
    }
    try {
      if (r.kind == ExportKind::Png) savePng(r.path);
      else saveScene(r.path);
      core_.setMessage("wrote " + r.path);
    } catch (const std::exception& e) {
      core_.setMessage(e.what());
    }
  }
}

viz::Frame Session::sceneAndOverlays() {
  // the core's frame at the playhead; until it has one, the last picture
  viz::Frame frame;
  if (std::optional<viz::Frame> now = core_.pictureFrame(width_, height_)) {
    frame = std::move(*now);
    last_frame_ = frame;
  } else if (last_frame_.width == width_ && last_frame_.height == height_) {
    frame = last_frame_;
  } else {
    frame.width = width_;
    frame.height = height_;
  }
  // the panels' plots over it, on the panels' background
  ui_->makeCurrent();
  const ImVec4 bg = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
  addDiagnosticsPlot(frame, core_, view_, bg);
  addSweepPlot(frame, core_, view_, bg);
  addPerturbation(frame, core_);
  return frame;
}

const image::Image& Session::render() {
  const auto t0 = Clock::now();
  std::lock_guard lock(render::imguiLock());
  core_.beginFrame();
  ensureRenderer();
  core_.preparePicture(width_, height_);

  // the panels (they send the core commands, so the picture is built after them)
  ui_->newFrame(width_, height_, pending_wall_s_ > 0 ? pending_wall_s_ : 1.0 / 60);
  pending_wall_s_ = 0;
  view_.clearRects();
  if (view_.panels.all) drawPanels(core_, view_);
  ui_->endFrame();
  view_.relayout = false;
  carryOutExports();
  core_.preparePicture(width_, height_);

  // the picture, the panels over it in the same framebuffer, then the read back
  const viz::Frame frame = sceneAndOverlays();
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

// --- exports that need GL

image::Image Session::sceneFrame() {
  std::lock_guard lock(render::imguiLock());
  const scene::SceneSpec& spec = core_.spec();
  // a new scene: a new renderer (its size, its msaa)
  if (!still_renderer_ || still_spec_ != core_.specVersion())
    still_renderer_ = std::make_unique<render::OffscreenRenderer>(render::RenderOptions{spec.render.width, spec.render.height, spec.render.msaa});
  still_spec_ = core_.specVersion();
  const std::optional<viz::Frame> frame = core_.stillFrame();
  if (!frame) throw render::RenderError("the simulation has not reached the playhead yet");
  return still_renderer_->draw(*frame);
}

void Session::savePng(const std::string& path) { image::writePng(sceneFrame(), path); }

void Session::startVideo(const std::string& path) {
  core_.setMessage(video_.start(core_.spec(), path) ? "rendering " + path : "a video export is already running");
}

}  // namespace ambient::viewer
