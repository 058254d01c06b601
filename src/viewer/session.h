#pragma once
// Session: one interactive view of a scene, with no window-system code: a SessionCore (the
// scene, its edits, the simulation thread, the history, playback, camera, sweep, perturbations;
// no ImGui, no GL, session_core.h) and its view (the Dear ImGui panels, which send the core
// commands, and an off-screen renderer drawing the core's frames with the panels over them).
// A front-end only moves events in (handle) and images out (render); call every method from
// one thread (the one that renders: it owns the OSMesa context). The methods below the
// front-end's are the core's and the view's, for scripts and tests.
#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "image/image.h"
#include "viewer/session_core.h"
#include "viewer/video_export.h"
#include "viewer/view_state.h"

namespace ambient::render {
class OffscreenRenderer;
class OffscreenTarget;
class Renderer;
class UiLayer;
}

namespace ambient::viewer {

class UiContext;

class Session {
 public:
  // Loads the scene and starts simulating it. Throws scene::SceneError for a bad file or --set.
  explicit Session(const SessionOptions& options);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  // --- the front-end's side
  void handle(const InputEvent& event);
  // Moves the playhead by `wall_s` seconds of wall-clock time (times speed and pace).
  void tick(double wall_s);
  // The picture at the playhead with the panels over it, at the size of the last Resize.
  // Valid until the next call. Throws render::RenderError.
  const image::Image& render();
  bool quitRequested() const { return core_.quitRequested(); }
  bool escQuits() const { return core_.escQuits(); }
  // Whether render() would show anything new (input, playing, simulation or export progress);
  // a front-end may skip idle frames.
  bool needsRender() const;
  // Reloads the scene file if it changed on disk (tick() checks twice a second, playing or
  // paused). The edits and the camera stay; a file that does not load leaves the last good
  // scene (reloadError says why, and the Playback panel shows it at once).
  bool reloadIfChanged() { return core_.reloadIfChanged(); }
  const std::string& reloadError() const { return core_.reloadError(); }
  int width() const { return width_; }
  int height() const { return height_; }
  SessionCore& core() { return core_; }
  const SessionCore& core() const { return core_; }

  // --- what the panels and keys do (scripts and tests call these too)
  Playback& playback() { return core_.playback(); }
  const Playback& playback() const { return core_.playback(); }
  // Applies `key` = `value` (TOML text, as --set takes it) if the scene's validator accepts it;
  // an edit of the simulation starts it again from t = 0, or with resimulateFromPlayhead() on,
  // continues from the state at the playhead (a branch, see below). Returns the validator's
  // message when it refuses, or that of any other exception on the way (the scene and the
  // edits are then as they were), nothing when accepted. Never throws for a bad key or value.
  std::optional<std::string> edit(const std::string& key, const std::string& value) { return core_.edit(key, value); }
  std::optional<std::string> unedit(const std::string& key) { return core_.unedit(key); }
  // the refusal of each key's last edit, for the most recently refused Refusals::kMaxKeys keys
  const std::map<std::string, std::string>& refusals() const { return core_.refusals(); }
  const scene::SceneSpec& spec() const { return core_.spec(); }
  // Re-simulate from the playhead (default off: from t = 0). On, an edit of a parameter keeps
  // the history up to the sample at the playhead and continues from its state with the new
  // parameters (the runs before stay as they were up to their own branch times). An edit of
  // the initial state or of the sample grid (t_end, fps, duration), a playhead at t = 0, or a
  // system that cannot continue (status().branch_refused) simulates from t = 0 instead.
  bool resimulateFromPlayhead() const { return core_.resimulateFromPlayhead(); }
  void setResimulateFromPlayhead(bool on) { core_.setResimulateFromPlayhead(on); }
  // the parameters of the current run and the samples after which each applies
  const std::vector<RunSegment>& segments() const { return core_.segments(); }
  const Edits& edits() const { return core_.edits(); }
  const RunHistory& history() const { return core_.history(); }
  long generation() const { return core_.generation(); }
  HistoryStatus status() const { return core_.status(); }
  // Waits (at most timeout_s) for the current run to reach t_end / for the sample at the playhead.
  bool waitForSimulation(double timeout_s) const { return core_.waitForSimulation(timeout_s); }
  bool waitForPlayhead(double timeout_s) const { return core_.waitForPlayhead(timeout_s); }
  // the last history sample the picture showed (on the sample grid), and its generation (-1 before any)
  long shownSample() const { return core_.shownSample(); }
  long shownGeneration() const { return core_.shownGeneration(); }

  // camera: the region of the main panel the last frame showed; pan/zoom make it a fixed camera
  void pan(float dx_px, float dy_px) { core_.pan(dx_px, dy_px); }
  void zoom(float x_px, float y_px, double factor) { core_.zoom(x_px, y_px, factor); }
  void fit() { core_.fit(); }
  std::optional<CameraView> camera() const { return core_.camera(); }

  // --- sweep (scenes with a [sweep]): the response curve, computed on its own thread
  bool hasSweep() const { return core_.hasSweep(); }
  SweepCurve* sweep() { return core_.sweep(); }
  // Starts the curve again (after a cancel; an edit that changes it restarts it by itself).
  void restartSweep() { core_.restartSweep(); }
  // the swept parameter's value in the current scene, if the Scene panel knows it
  std::optional<double> sweptValue() const { return core_.sweptValue(); }
  // Loads sweep value i (sets the parameter to it; the session simulates that run).
  std::optional<std::string> loadSweepValue(size_t i) { return core_.loadSweepValue(i); }
  // the sweep value nearest to (x, y) px on the last drawn curve (within `radius_px`)
  std::optional<size_t> sweepValueAt(float x, float y, float radius_px) const { return view_.sweepValueAt(x, y, radius_px); }
  void setSweepPlotRect(const std::array<float, 4>& window, const std::array<float, 4>& plot) {
    view_.sweep_window = window;
    view_.sweep_rect = plot;
  }
  // px of each computed value's point on the last drawn curve, in sweep order
  const std::vector<std::array<float, 2>>& sweepPointsPx() const { return view_.sweep_points_px; }

  PanelsShown& panels() { return view_.panels; }
  int plotColumn() const { return core_.plotColumn(); }
  void setPlotColumn(int c) { core_.setPlotColumn(c); }
  const std::vector<std::string>& columns() const { return core_.columns(); }
  // the rectangle (x, y, w, h px) a widget took in the last frame, by its key (tests aim at it)
  std::optional<std::array<float, 4>> widget(const std::string& key) const;
  void noteWidget(const std::string& key, const std::array<float, 4>& rect) { view_.widgets[key] = rect; }
  void setPlotRect(const std::array<float, 4>& window, const std::array<float, 4>& plot) {
    view_.plot_window = window;
    view_.plot_rect = plot;
  }
  double lastRenderMs() const { return render_ms_; }
  // whether this frame lays the panels out again (the first frame, and the first after a resize)
  bool relayout() const { return view_.relayout; }

  // --- perturbations, recorded as the scene's [[event]]s (perturb.h, session_perturb.cpp)
  PerturbSettings& perturbSettings() { return core_.perturbSettings(); }
  // Records one event (an inline table, study/perturb.h) and simulates again from t = 0;
  // the validator's message when the scene refuses it (nothing recorded then).
  std::optional<std::string> recordEvent(const std::string& table) { return core_.recordEvent(table); }
  std::optional<std::string> recordEvents(const std::vector<std::string>& tables) { return core_.recordEvents(tables); }
  std::vector<std::string> recordedEvents() const { return core_.recordedEvents(); }
  void clearEvents() { core_.clearEvents(); }
  // E: an ejection at the playhead with the settings' (Γ, α), if the scene takes ejections
  std::optional<std::string> fireEjection() { return core_.fireEjection(); }
  const std::optional<PerturbDrag>& drag() const { return core_.drag(); }
  // where a point of the view frame is in the last picture, px (tests aim at bodies with it)
  std::optional<std::array<float, 2>> pixelOf(double x, double y) const { return core_.pixelOf(x, y); }
  // what a pointer can grab in the sample on screen (study::grabTargets)
  std::vector<study::GrabTarget> grabTargets() const { return core_.grabTargets(); }

  // --- export
  // The picture alone at the scene's [render] size at the playhead: the pixels `ambient render
  // saved.toml --at t` gives for a scene saved now (saveScene). Needs the sample at the playhead.
  image::Image sceneFrame();
  void savePng(const std::string& path);
  // A scene file holding the edits, the camera and the playhead as [render] at (TOML: the
  // scene's own keys plus these), so `ambient render saved.toml -o x.png` draws sceneFrame().
  void saveScene(const std::string& path) const { core_.saveScene(path); }
  std::string sceneText() const { return core_.sceneText(); }
  VideoExport& video() { return video_; }
  void startVideo(const std::string& path);
  std::string message() const { return core_.message(); }  // the last export's result
  // the Playback panel's file name field (without extension), NUL-terminated
  std::array<char, 256>& exportStem() { return core_.exportStem(); }
  void setMessage(const std::string& m) { core_.setMessage(m); }
  // The export file for the stem field and `extension` (".png"): in the export directory, the
  // stem reduced to its last path component without leading dots ("../x" -> "x"), so an
  // export never leaves that directory.
  std::string exportPath(const std::string& extension) const { return core_.exportPath(extension); }
  const std::map<std::string, std::array<float, 4>>& widgets() const { return view_.widgets; }

 private:
  void shortcut(Key key);
  void ensureRenderer();
  void releaseTarget();
  void carryOutExports();  // the PNG and MP4 exports the panels asked the core for
  viz::Frame sceneAndOverlays();

  SessionCore core_;
  ViewState view_;
  std::unique_ptr<UiContext> ui_;
  // the picture and the panels: an OSMesa target of width_ × height_, the renderer drawing the
  // scene into it and the panels' ImGui backend, all in the target's context
  std::unique_ptr<render::OffscreenTarget> target_;
  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<render::UiLayer> ui_layer_;
  std::unique_ptr<render::OffscreenRenderer> still_renderer_;  // at the scene's render size
  long still_spec_ = -1;  // the core's specVersion it was made for
  VideoExport video_;

  int width_, height_;
  float renderer_scale_ = 0;
  double pending_wall_s_ = 0;     // wall time since the last render (ImGui's DeltaTime)
  viz::Frame last_frame_;         // the last picture (kept while a new run has no sample yet)
  image::Image image_;
  // what the last frame showed, for needsRender
  struct RenderStamp {
    long events = -1, reloads = -1, generation = -1, samples = -1;
    bool complete = false;
    double t = -1;
    bool playing = false, exporting = false;
    int exported = 0, width = 0, height = 0;
    bool operator==(const RenderStamp&) const = default;
  };
  RenderStamp stampNow() const;
  RenderStamp stamp_;
  long events_ = 0;
  int settle_ = 0;
  double render_ms_ = 0;
};

}  // namespace ambient::viewer
