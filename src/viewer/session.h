#pragma once
// Session: one interactive view of a scene, with no window-system code. It owns the edited
// scene, a simulation thread that runs ahead of the playhead, the history of samples (so
// seeking back is instant), the camera, the Dear ImGui panels and an off-screen renderer.
// A front-end only moves events in (handle) and images out (render); call every method from
// one thread (the one that renders: it owns the OSMesa context).
#include <array>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "image/image.h"
#include "scene/load_scene.h"
#include "study/perturb.h"
#include "viewer/camera_control.h"
#include "viewer/edits.h"
#include "viewer/history.h"
#include "viewer/input.h"
#include "viewer/perturb.h"
#include "viewer/playback.h"
#include "viewer/refusals.h"
#include "viewer/sim_worker.h"
#include "viewer/sweep_curve.h"
#include "viewer/video_export.h"

namespace ambient::render {
class OffscreenRenderer;
class OffscreenTarget;
class Renderer;
class UiLayer;
}

namespace ambient::viewer {

class UiContext;

struct SessionOptions {
  std::string scene;               // path of the .toml file
  std::vector<std::string> sets;   // --set key=value
  int width = 1280, height = 720;  // px of the image render() gives
  float ui_scale = 1;              // panels and fonts
  bool playing = true;             // start playing
  double at = 0;                   // s, the playhead at the start
  std::string export_dir;          // where Save PNG / Save as scene / Render MP4 write ("" = cwd)
  bool esc_quits = true;           // Esc asks the front-end to close (a window; a served page has no such key)
};

// which panels are open
struct PanelsShown {
  bool all = true;  // Tab hides every panel
  bool playback = true, scene = true, view = true, diagnostics = true, sweep = true, help = false;
};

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
  bool quitRequested() const { return quit_; }
  bool escQuits() const { return esc_quits_; }
  // Whether render() would show anything new (input, playing, simulation or export progress);
  // a front-end may skip idle frames.
  bool needsRender() const;
  // Reloads the scene file if it changed on disk (tick() checks twice a second, playing or
  // paused). The edits and the camera stay; a file that does not load leaves the last good
  // scene (reloadError says why, and the Playback panel shows it at once).
  bool reloadIfChanged();
  const std::string& reloadError() const { return reload_error_; }
  int width() const { return width_; }
  int height() const { return height_; }

  // --- what the panels and keys do (scripts and tests call these too)
  Playback& playback() { return *playback_; }
  const Playback& playback() const { return *playback_; }
  // Applies `key` = `value` (TOML text, as --set takes it) if the scene's validator accepts it;
  // an edit of the simulation starts it again from t = 0, or with resimulateFromPlayhead() on,
  // continues from the state at the playhead (a branch, see below). Returns the validator's
  // message when it refuses, or that of any other exception on the way (the scene and the
  // edits are then as they were), nothing when accepted. Never throws for a bad key or value.
  std::optional<std::string> edit(const std::string& key, const std::string& value);
  std::optional<std::string> unedit(const std::string& key);
  // the refusal of each key's last edit, for the most recently refused Refusals::kMaxKeys keys
  const std::map<std::string, std::string>& refusals() const { return refusals_.byKey(); }
  const scene::SceneSpec& spec() const { return spec_; }
  // Re-simulate from the playhead (default off: from t = 0). On, an edit of a parameter keeps
  // the history up to the sample at the playhead and continues from its state with the new
  // parameters (the runs before stay as they were up to their own branch times). An edit of
  // the initial state or of the sample grid (t_end, fps, duration), a playhead at t = 0, or a
  // system that cannot continue (status().branch_refused) simulates from t = 0 instead.
  bool resimulateFromPlayhead() const { return from_playhead_; }
  void setResimulateFromPlayhead(bool on) { from_playhead_ = on; }
  // the parameters of the current run and the samples after which each applies
  const std::vector<RunSegment>& segments() const { return segments_; }
  const Edits& edits() const { return edits_; }
  const History& history() const { return history_; }
  long generation() const { return generation_; }
  HistoryStatus status() const { return history_.status(); }
  // Waits (at most timeout_s) for the current run to reach t_end / for the sample at the playhead.
  bool waitForSimulation(double timeout_s) const;
  bool waitForPlayhead(double timeout_s) const;
  // the last history sample the picture showed, and its generation (-1 before any)
  long shownSample() const { return shown_sample_; }
  long shownGeneration() const { return shown_generation_; }

  // camera: the region of the main panel the last frame showed; pan/zoom make it a fixed camera
  void pan(float dx_px, float dy_px);
  void zoom(float x_px, float y_px, double factor);
  void fit();
  std::optional<CameraView> camera() const;

  // --- sweep (scenes with a [sweep]): the response curve, computed on its own thread
  bool hasSweep() const { return sweep_ != nullptr; }
  SweepCurve* sweep() { return sweep_.get(); }
  // Starts the curve again (after a cancel; an edit that changes it restarts it by itself).
  void restartSweep();
  // the swept parameter's value in the current scene, if the Scene panel knows it
  std::optional<double> sweptValue() const;
  // Loads sweep value i (sets the parameter to it; the session simulates that run).
  std::optional<std::string> loadSweepValue(size_t i);
  // the sweep value nearest to (x, y) px on the last drawn curve (within `radius_px`)
  std::optional<size_t> sweepValueAt(float x, float y, float radius_px) const;
  void setSweepPlotRect(const std::array<float, 4>& window, const std::array<float, 4>& plot);
  // px of each computed value's point on the last drawn curve, in sweep order
  const std::vector<std::array<float, 2>>& sweepPointsPx() const { return sweep_points_px_; }

  PanelsShown& panels() { return panels_; }
  int plotColumn() const { return plot_column_; }
  void setPlotColumn(int c) { plot_column_ = c; }
  const std::vector<std::string>& columns() const { return columns_; }
  // the rectangle (x, y, w, h px) a widget took in the last frame, by its key (tests aim at it)
  std::optional<std::array<float, 4>> widget(const std::string& key) const;
  void noteWidget(const std::string& key, const std::array<float, 4>& rect) { widgets_[key] = rect; }
  void setPlotRect(const std::array<float, 4>& window, const std::array<float, 4>& plot);
  double lastRenderMs() const { return render_ms_; }
  // whether this frame lays the panels out again (the first frame, and the first after a resize)
  bool relayout() const { return relayout_; }

  // --- perturbations, recorded as the scene's [[event]]s (perturb.h, session_perturb.cpp)
  PerturbSettings& perturbSettings() { return perturb_; }
  // Records one event (an inline table, study/perturb.h) and simulates again from t = 0;
  // the validator's message when the scene refuses it (nothing recorded then).
  std::optional<std::string> recordEvent(const std::string& table);
  std::optional<std::string> recordEvents(const std::vector<std::string>& tables);
  std::vector<std::string> recordedEvents() const { return edits_.appended("event"); }
  void clearEvents();
  // E: an ejection at the playhead with the settings' (Γ, α), if the scene takes ejections
  std::optional<std::string> fireEjection();
  const std::optional<PerturbDrag>& drag() const { return drag_; }
  // where a point of the view frame is in the last picture, px (tests aim at bodies with it)
  std::optional<std::array<float, 2>> pixelOf(double x, double y) const;
  // what a pointer can grab in the sample on screen (study::grabTargets)
  std::vector<study::GrabTarget> grabTargets() const;

  // --- export
  // The picture alone at the scene's [render] size at the playhead: the pixels `ambient render
  // saved.toml --at t` gives for a scene saved now (saveScene). Needs the sample at the playhead.
  image::Image sceneFrame();
  void savePng(const std::string& path);
  // A scene file holding the edits, the camera and the playhead as [render] at (TOML: the
  // scene's own keys plus these), so `ambient render saved.toml -o x.png` draws sceneFrame().
  void saveScene(const std::string& path) const;
  std::string sceneText() const;
  VideoExport& video() { return video_; }
  void startVideo(const std::string& path);
  std::string message() const { return message_; }       // the last export's result
  // the Playback panel's file name field (without extension), NUL-terminated
  std::array<char, 256>& exportStem() { return export_stem_; }
  void setMessage(const std::string& m) { message_ = m; }
  // The export file for the stem field and `extension` (".png"): in the export directory, the
  // stem reduced to its last path component without leading dots ("../x" -> "x"), so an
  // export never leaves that directory.
  std::string exportPath(const std::string& extension) const;
  const std::map<std::string, std::array<float, 4>>& widgets() const { return widgets_; }

 private:
  // restart: simulate again; branch: an edit of `key` that may continue from the playhead
  void applySpec(scene::SceneSpec spec, bool restart_simulation, const std::string& edited_key = "");
  // The scene with the edits `next` (after an edit of `key`), if it loads and the session takes
  // it; else the message of the exception, and the scene and the edits stay as they were.
  std::optional<std::string> applyEdits(Edits next, const std::string& key, bool restart_simulation);
  // Makes `doc` with `edits` (giving `spec`) the session's scene; an exception on the way puts
  // the scene before back and passes on.
  void commit(std::shared_ptr<const scene::SceneDocument> doc, Edits edits, scene::SceneSpec spec,
              const std::string& key, bool restart_simulation);
  bool branchSimulation(const std::string& edited_key, const Timeline& before);
  void updateSweep();
  void addSweepPlot(viz::Frame& frame);
  void shortcut(Key key);
  void mouseOnScene(const InputEvent& event);
  std::optional<std::array<double, 2>> viewPoint(float x_px, float y_px) const;
  std::optional<study::RunSample> shownSampleData() const;
  bool perturbPress();     // true: a perturbation took the press (else it pans)
  void perturbRelease();
  void perturbTick();      // records the drag's spring force over the time just played
  void addPerturbation(viz::Frame& frame) const;  // the drag's spring, drawn
  void ensureRenderer();
  void releaseTarget();
  viz::Frame pictureFrame(Picture& picture, long& shown);
  void addPlot(viz::Frame& frame);
  void setCamera(const CameraView& c);
  std::optional<CameraView> currentCamera() const;

  std::shared_ptr<const scene::SceneDocument> doc_;  // shared with the sweep thread
  std::string scene_path_;
  Edits edits_;
  scene::SceneSpec spec_;
  long generation_ = 0;
  History history_;
  std::unique_ptr<SimWorker> worker_;
  std::vector<RunSegment> segments_;
  bool from_playhead_ = false;
  std::unique_ptr<SweepCurve> sweep_;
  std::optional<std::array<float, 4>> sweep_window_, sweep_rect_;
  // the last drawn curve: its points' px (per sweep value, NaN if not drawn)
  std::vector<std::array<float, 2>> sweep_points_px_;
  std::unique_ptr<Playback> playback_;
  std::unique_ptr<UiContext> ui_;
  // the picture and the panels: an OSMesa target of width_ × height_, the renderer drawing the
  // scene into it and the panels' ImGui backend, all in the target's context
  std::unique_ptr<render::OffscreenTarget> target_;
  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<render::UiLayer> ui_layer_;
  std::unique_ptr<Picture> picture_;            // at width_ × height_
  std::unique_ptr<render::OffscreenRenderer> still_renderer_;  // at the scene's render size
  std::unique_ptr<Picture> still_picture_;
  VideoExport video_;

  int width_, height_;
  float ui_scale_;
  float renderer_scale_ = 0;
  double pending_wall_s_ = 0;     // wall time since the last render (ImGui's DeltaTime)
  viz::Frame last_frame_;         // the last picture (kept while a new run has no sample yet)
  long shown_sample_ = -1, shown_generation_ = -1;
  image::Image image_;
  PanelsShown panels_;
  Refusals refusals_;
  std::map<std::string, std::array<float, 4>> widgets_;
  std::vector<std::string> columns_;
  int plot_column_ = 0;
  std::optional<std::array<float, 4>> plot_window_, plot_rect_;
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
  long reloads_ = 0;  // changes of the scene file seen, loaded or not
  int settle_ = 0;
  std::filesystem::file_time_type file_time_{};
  double since_file_check_ = 0;  // s of wall time
  std::string reload_error_;
  bool dragging_scene_ = false;
  PerturbSettings perturb_;
  std::optional<PerturbDrag> drag_;
  std::optional<std::array<float, 2>> fluid_press_;  // px of a press that may drop a point circulation
  bool relayout_ = true;
  float mouse_x_ = 0, mouse_y_ = 0;
  bool quit_ = false;
  double render_ms_ = 0;
  std::string message_;
  std::array<char, 256> export_stem_{"ambient_view"};
  std::string export_dir_;
  bool esc_quits_ = true;  // SessionOptions::esc_quits
};

}  // namespace ambient::viewer
