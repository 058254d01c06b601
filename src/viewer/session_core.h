#pragma once
// SessionCore: what a session is, without ImGui or GL. It owns the edited scene and its
// validation, the simulation thread and its branches, the history of samples, the playhead,
// the camera (as [view] keys), the sweep curve, the recording of perturbations as [[event]]s,
// the scene file's reload and the exports that need no GL (the scene text). The view
// (session.h: panels, widget rectangles, the off-screen picture) sends it commands and draws
// the frames it builds. Call every method from one thread (the session's).
#include <array>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scene/load_scene.h"
#include "study/perturb.h"
#include "viewer/camera_control.h"
#include "viewer/edits.h"
#include "viewer/input.h"
#include "viewer/perturb.h"
#include "viewer/playback.h"
#include "viewer/refusals.h"
#include "viewer/run_history.h"
#include "viewer/sim_worker.h"
#include "viewer/sweep_curve.h"

namespace ambient::viewer {

struct SessionOptions {
  std::string scene;               // path of the .toml file
  std::vector<std::string> sets;   // --set key=value
  int width = 1280, height = 720;  // px of the image render() gives
  float ui_scale = 1;              // panels and fonts
  bool playing = true;             // start playing
  double at = 0;                   // s, the playhead at the start
  std::string export_dir;          // where Save PNG / Save as scene / Render MP4 write ("" = cwd)
  bool esc_quits = true;           // Esc asks the front-end to close (a window; a served page has no such key)
  size_t history_bytes = RunHistory::kDefaultCapBytes;  // the history's cap
  std::string front_end = "ambient view";  // who saves a scene, for its header line
};

// an export the view carries out (it needs GL): the picture as PNG, the run as MP4
enum class ExportKind { Png, Scene, Video };
struct ExportRequest {
  ExportKind kind;
  std::string path;
};

class SessionCore {
 public:
  // Loads the scene and starts simulating it. Throws scene::SceneError for a bad file or --set.
  explicit SessionCore(const SessionOptions& options);
  SessionCore(const SessionCore&) = delete;
  SessionCore& operator=(const SessionCore&) = delete;

  // --- time: the playhead moves by `wall_s` s of wall-clock time (times speed and pace); the
  // scene file is checked twice a second, a drag records its force
  void tick(double wall_s);
  // Reloads the scene file if it changed on disk. The edits and the camera stay; a file that
  // does not load leaves the last good scene (reloadError says why).
  bool reloadIfChanged();
  const std::string& reloadError() const { return reload_error_; }
  long reloads() const { return reloads_; }  // changes of the scene file seen, loaded or not

  // --- edits (Session::edit says what they do)
  std::optional<std::string> edit(const std::string& key, const std::string& value);
  std::optional<std::string> unedit(const std::string& key);
  const std::map<std::string, std::string>& refusals() const { return refusals_.byKey(); }
  const scene::SceneSpec& spec() const { return spec_; }
  const Edits& edits() const { return edits_; }
  bool resimulateFromPlayhead() const { return from_playhead_; }
  void setResimulateFromPlayhead(bool on) { from_playhead_ = on; }
  const std::vector<RunSegment>& segments() const { return segments_; }

  // --- the run and the playhead
  Playback& playback() { return *playback_; }
  const Playback& playback() const { return *playback_; }
  const RunHistory& history() const { return history_; }
  long generation() const { return generation_; }
  HistoryStatus status() const { return history_.status(); }
  bool waitForSimulation(double timeout_s) const;
  bool waitForPlayhead(double timeout_s) const;
  long shownSample() const { return shown_sample_; }  // index on the sample grid, -1 before any
  long shownGeneration() const { return shown_generation_; }
  const std::vector<std::string>& columns() const { return columns_; }
  int plotColumn() const { return plot_column_; }
  void setPlotColumn(int c) { plot_column_ = c; }
  // counts the scenes taken (every edit, reload or refusal put back): what a frame was made for
  long specVersion() const { return spec_version_; }

  // --- frames (plain data, viz::Frame): the picture at the playhead at width × height px, or
  // nothing while the run has not reached it (the view shows its last picture then); the last
  // one built is what the camera and the pointer work on
  std::optional<viz::Frame> pictureFrame(int width, int height);
  // The picture at the scene's [render] size at the playhead (waits for its sample), as
  // `ambient render saved.toml --at t` draws it; nothing if the run does not get there.
  std::optional<viz::Frame> stillFrame();
  // Makes the picture of width × height px now (a scene it cannot draw throws here).
  void preparePicture(int width, int height);
  void resetPictures();  // the view's picture starts again (a new target or size)
  // Called as a frame begins: a branch the system refused becomes a run from t = 0.
  void beginFrame();

  // --- input the view's panels did not take
  // Space, arrows, Home/End/R, L, F, P, E, Esc; false for a key that is not the core's
  bool shortcut(Key key);
  // the pointer on the picture: drags pan (or perturb), the wheel zooms
  void pointer(const InputEvent& event, bool panels_have_mouse);
  bool quitRequested() const { return quit_; }
  bool escQuits() const { return esc_quits_; }

  // --- camera
  void pan(float dx_px, float dy_px);
  void zoom(float x_px, float y_px, double factor);
  void fit();
  std::optional<CameraView> camera() const;

  // --- sweep
  bool hasSweep() const { return sweep_ != nullptr; }
  SweepCurve* sweep() { return sweep_.get(); }
  void restartSweep();
  std::optional<double> sweptValue() const;
  std::optional<std::string> loadSweepValue(size_t i);

  // --- perturbations
  PerturbSettings& perturbSettings() { return perturb_; }
  std::optional<std::string> recordEvent(const std::string& table);
  std::optional<std::string> recordEvents(const std::vector<std::string>& tables);
  std::vector<std::string> recordedEvents() const { return edits_.appended("event"); }
  void clearEvents();
  std::optional<std::string> fireEjection();
  const std::optional<PerturbDrag>& drag() const { return drag_; }
  std::optional<std::array<float, 2>> pixelOf(double x, double y) const;
  std::vector<study::GrabTarget> grabTargets() const;

  // --- export
  std::string sceneText() const;
  void saveScene(const std::string& path) const;
  std::string exportPath(const std::string& extension) const;
  std::array<char, 256>& exportStem() { return export_stem_; }
  // Asks for an export to the stem field's file: a scene is written at once (message says
  // so), a PNG or an MP4 waits for the view (takeExportRequests).
  void requestExport(ExportKind kind);
  std::vector<ExportRequest> takeExportRequests();
  const std::string& message() const { return message_; }
  void setMessage(const std::string& m) { message_ = m; }

 private:
  // a picture of the run and the first sample it was made with (the cap drops the oldest)
  struct PictureSlot {
    std::unique_ptr<Picture> picture;
    long first = 0;
  };
  void applySpec(scene::SceneSpec spec, bool restart_simulation, const std::string& edited_key = "");
  std::optional<std::string> applyEdits(Edits next, const std::string& key, bool restart_simulation);
  void commit(std::shared_ptr<const scene::SceneDocument> doc, Edits edits, scene::SceneSpec spec,
              const std::string& key, bool restart_simulation);
  bool branchSimulation(const std::string& edited_key, const Timeline& before);
  std::optional<std::string> refusedUnlessTaken(const std::string& key, std::optional<std::string> refused);
  void updateSweep();
  std::optional<viz::Frame> frameOf(PictureSlot& slot, int width, int height, long& shown);
  std::optional<std::array<double, 2>> viewPoint(float x_px, float y_px) const;
  std::optional<study::RunSample> shownSampleData() const;
  bool perturbPress();
  void perturbRelease();
  void perturbTick();
  void setCamera(const CameraView& c);
  std::optional<CameraView> currentCamera() const;

  std::shared_ptr<const scene::SceneDocument> doc_;  // shared with the sweep thread
  std::string scene_path_;
  Edits edits_;
  scene::SceneSpec spec_;
  long generation_ = 0;
  long spec_version_ = 0;
  RunHistory history_;
  std::unique_ptr<SimWorker> worker_;
  std::vector<RunSegment> segments_;
  bool from_playhead_ = false;
  std::unique_ptr<SweepCurve> sweep_;
  std::unique_ptr<Playback> playback_;
  Refusals refusals_;
  std::vector<std::string> columns_;
  int plot_column_ = 0;
  PictureSlot picture_, still_;
  int picture_width_, picture_height_;    // px, of the view's picture
  std::optional<viz::Panel> shown_panel_;  // the last picture's main panel (no items): camera, pointer
  long shown_sample_ = -1, shown_generation_ = -1;
  long reloads_ = 0;
  std::filesystem::file_time_type file_time_{};
  double since_file_check_ = 0;  // s of wall time
  std::string reload_error_;
  bool dragging_scene_ = false;
  PerturbSettings perturb_;
  std::optional<PerturbDrag> drag_;
  std::optional<std::array<float, 2>> fluid_press_;  // px of a press that may drop a point circulation
  float mouse_x_ = 0, mouse_y_ = 0;
  bool quit_ = false;
  std::string message_;
  std::array<char, 256> export_stem_{"ambient_view"};
  std::string export_dir_;
  bool esc_quits_ = true;
  std::string front_end_;  // "ambient view" or "ambient serve", in a saved scene's header
  std::vector<ExportRequest> exports_;
};

}  // namespace ambient::viewer
