#pragma once
// The subcommands. Each returns an exit code (see errors.h) or throws SceneError, UsageError,
// SimulationError, RenderError or EncodeError, which main maps onto exit codes.
#include <optional>
#include <string>
#include <vector>

namespace ambient::app {

// what every scene-reading command shares
struct SceneArgs {
  std::string scene;               // path of the .toml file
  std::vector<std::string> sets;   // --set key=value, in order
  bool quiet = false;
};

struct RenderArgs : SceneArgs {
  std::string output;              // .mp4 video, .png still, or a directory ending in '/'
  std::optional<double> at;        // still: simulated time, s
  std::optional<int> width, height;
  std::optional<double> fps;
  std::string frames;              // "A:B": frames A..B-1 of the sequence
  std::optional<int> crf;
  std::string preset;
  std::string data;                // figure stills: the plotted data as CSV
  bool sweep = false;              // the [sweep] animation: each value's run beside the curve
};
int runRender(const RenderArgs& args);

struct SimulateArgs : SceneArgs {
  std::string csv;                 // per-sample table (required unless --metric)
  double every = 0;                // s between rows; 0 = the default 0.1 s
  std::string vortices_csv, ejections_csv;
  bool metric = false;             // print the [sweep] metric of this single point
};
int runSimulate(const SimulateArgs& args);

struct SweepArgs : SceneArgs {
  std::string csv;
  int jobs = 0;                    // 0 = all cores
};
int runSweep(const SweepArgs& args);

struct ViewArgs : SceneArgs {
  int width = 1280, height = 720;  // window size, screen coordinates
  bool paused = false;             // start paused
  double at = 0;                   // s, the playhead at the start
  double exit_after = 0;           // s of wall time, then close (tests)
  std::string screenshot;          // PNG of the last image shown, written on exit
};
int runView(const ViewArgs& args);

struct CompareArgs {
  std::string expected, actual, diff;
  int max_abs = 2;
  double max_fraction = 0.0005;
};
int runCompare(const CompareArgs& args);

struct BenchArgs {
  std::string what = "all";        // all | render | sweep | vortex | still
  int frames = 300;
  int width = 1920, height = 1080;
  std::string scene;               // default: the default scene
  std::string preset = "veryfast";
  int crf = 20;
  int repeat = 3;                  // render benchmark: runs of each kind, best kept
};
int runBench(const BenchArgs& args);

// the scene rendered by scripts/demo and benchmarked by default
std::string defaultScenePath();

// Rows per read back band of a video frame (render::Renderer::drawInBands): 32 rows of 1080p
// RGBA are 240 KB, which stay in the core's L2 cache from read back to conversion.
constexpr int kVideoBandRows = 32;

}  // namespace ambient::app
