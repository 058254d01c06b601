#pragma once
// The subcommands. Each returns an exit code (see errors.h) or throws SceneError, UsageError,
// SimulationError, RenderError or EncodeError, which main maps onto exit codes.
#include <optional>
#include <string>
#include <vector>

#include "bench/bench_suite.h"

namespace ambient::app {

// what every scene-reading command shares
struct SceneArgs {
  std::string scene;               // path of the .toml file
  std::vector<std::string> sets;   // --set key=value, in order
  bool quiet = false;
};

struct RenderArgs : SceneArgs {
  std::string output;              // .mp4/.gif/.webm/.mov video, .png still, .pdf/.svg figure, or
                                   // a directory ending in '/'
  std::optional<double> at;        // still: simulated time, s
  std::optional<int> width, height;
  std::optional<double> fps;
  std::string frames;              // "A:B": frames A..B-1 of the sequence
  std::optional<int> crf;
  std::string preset;
  std::string data;                // figure stills: the plotted data as CSV
  bool sweep = false;              // the [sweep] animation: each value's run beside the curve
  std::string quality;             // --quality draft|talk|paper (render_quality.h)
  bool transparent = false;        // the background left out: alpha in PNG, WebM and MOV
};
int runRender(const RenderArgs& args);

struct SimulateArgs : SceneArgs {
  std::string csv;                 // per-sample table (required unless --metric)
  double every = 0.1;              // s between rows
  std::string vortices_csv, ejections_csv;
  bool metric = false;             // print the [sweep] metric of this single point
};
int runSimulate(const SimulateArgs& args);

struct SweepArgs : SceneArgs {
  std::string csv;
  int jobs = 0;                    // 0 = all cores
  std::string shard;               // "K/N": this shard's points only, as a part (sweep_parts.h)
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

struct ServeArgs : SceneArgs {
  int port = 8080;                 // 0: any free port
  std::string bind = "127.0.0.1";  // this machine only
  std::string token;               // "" = from token_file, AMBIENT_SERVE_TOKEN, or random
  std::string token_file;          // the token's file (not visible in `ps`)
  bool no_token = false;           // no token at all (warned)
  std::vector<std::string> allow_origins, allow_hosts;  // beside the server's own
  std::string out = "ambient-serve";  // exports and downloads
  int width = 1280, height = 720;  // until the first page says its size
  bool paused = false;
  double at = 0;
  int quality = 85;                // JPEG
  double exit_after = 0;           // s (tests)
};
int runServe(const ServeArgs& args);

struct CompareArgs {
  std::string expected, actual, diff;
  int max_abs = 2;
  double max_fraction = 0.0005;
};
int runCompare(const CompareArgs& args);

// `snapshot check|update MANIFEST` (snapshot_manifest.h): goldens of a manifest's cases
struct SnapshotArgs {
  bool update = false;              // true: write the goldens; false: check against them
  std::string manifest;             // the .toml manifest
  std::vector<std::string> only;    // these cases only (default: all)
  std::string report;               // check: directory of index.html
  std::string junit;                // check: JUnit XML file
  std::string out;                  // check: actual and diff images of failures (default: the
                                    // report directory, else snapshot-out)
  int jobs = 0;                     // worker processes, 0 = one per core
};
int runSnapshot(const SnapshotArgs& args);

enum class BenchWhat { All, Render, Still, Sweep, Vortex, View, Soak, Serve };  // View, Soak, Serve: not part of All
struct BenchArgs : bench::BenchOptions {
  BenchWhat what = BenchWhat::All;  // scene: empty = the default scene
  double video_s = 600;             // soak: seconds of video
};
int runBench(const BenchArgs& args);

// The scene benchmarked by default: scenes/beanie_passive.toml beside the binary or one folder
// above it (the build directory of a checkout). Throws UsageError when neither exists.
std::string defaultScenePath();

}  // namespace ambient::app
