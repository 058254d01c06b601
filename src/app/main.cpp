// ambient: simulate agents coupled through an ambient medium and render them headless.
// The CLI: parses options, runs a subcommand, maps errors onto exit codes (errors.h).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <map>

#include "app/allocator.h"
#include "app/commands.h"
#include "app/errors.h"
#include "app/scene_keys_cmd.h"
#include "app/signals.h"
#include "image/image_error.h"
#include "output/sink.h"
#include "render/renderer.h"
#include "scene/scene_error.h"
#include "viewer/panels.h"
#include "sim/stop.h"
#include "app/cluster_cli.h"

using namespace ambient;
using namespace ambient::app;

namespace {

void addSceneArgs(CLI::App* cmd, SceneArgs& a) {
  cmd->add_option("scene", a.scene, "Scene file (.toml)")->required();
  cmd->add_option("--set", a.sets,
                  "Override a scene key, e.g. --set platform.M=2.5 --set beanie.1.phi=0.8 "
                  "([[arrays]] numbered from 1)")
      ->take_all()
      ->allow_extra_args(false);
  cmd->add_flag("-q,--quiet", a.quiet, "No progress bar or notes");
}

CLI::App* addRender(CLI::App& app, RenderArgs& a) {
  auto* c = app.add_subcommand("render", "Render a scene to a video (MP4, GIF, WebM, MOV), a PNG still, a PNG sequence or a PDF/SVG figure");
  addSceneArgs(c, a);
  c->add_option("-o,--output", a.output,
                "out.mp4 (H.264), out.gif (looping, 640 px and 20 frames/s unless given), out.webm (VP9), "
                "out.mov (ProRes), out.png (a still), out/frames/ (PNG sequence), or out.pdf / out.svg "
                "(a [figure] as a vector figure)")
      ->required();
  c->add_option("--quality", a.quality,
                "draft (540p, 24 frames/s, quick), talk (1080p, 30 frames/s) or paper (4K, 60 frames/s): "
                "size, rate, crf and preset in one word; --width, --fps, --crf, --preset still win");
  c->add_flag("--transparent", a.transparent,
              "Leave out the background: alpha in a .png, a PNG sequence, a .webm (VP9 yuva420p) or a .mov "
              "(ProRes 4444), to lay over slides");
  c->add_option("--at", a.at, "Still: simulated time in s (default: [render] at, else t_end)");
  c->add_option("--width", a.width, "Width in px (videos are rounded up to even)");
  c->add_option("--height", a.height, "Height in px");
  c->add_option("--fps", a.fps, "Frames per second of video");
  c->add_option("--frames", a.frames, "Render frames A..B-1 only, e.g. --frames 0:60 (A: or :B too)");
  c->add_option("--crf", a.crf, "x264 constant rate factor 0..51 (default 20; lower is better)")
      ->check(CLI::Range(0, 51));
  c->add_option("--preset", a.preset, "x264 preset, ultrafast..veryslow (default veryfast; medium for finals)");
  c->add_option("--data", a.data, "Scenes with a [figure]: write the plotted data (panel, series, x, y) as CSV");
  c->add_flag("--sweep", a.sweep,
              "Scenes with a [sweep]: step through its values, each run ([render] sweep_seconds, "
              "default 2 s) beside the growing response curve");
  return c;
}

CLI::App* addSimulate(CLI::App& app, SimulateArgs& a) {
  auto* c = app.add_subcommand("simulate", "Simulate a scene and write its data as CSV (no rendering)");
  addSceneArgs(c, a);
  c->add_option("--csv", a.csv, "Per-sample table");
  c->add_option("--every", a.every, "Seconds between rows (default 0.1)");
  c->add_option("--vortices-csv", a.vortices_csv, "Vortex scenes: t, k, x, y, kappa per vortex and sample");
  c->add_option("--ejections-csv", a.ejections_csv, "Vortex scenes: t, gamma, alpha per ejection");
  c->add_flag("--metric", a.metric, "Report the [sweep] metric of this single point instead");
  return c;
}

CLI::App* addSweep(CLI::App& app, SweepArgs& a) {
  auto* c = app.add_subcommand("sweep", "Run the scene's [sweep] and write the metric per value as CSV");
  addSceneArgs(c, a);
  c->add_option("--csv", a.csv, "Output table")->required();
  c->add_option("-j,--jobs", a.jobs, "Parallel runs (default: all cores)")->check(CLI::NonNegativeNumber);
  c->add_option("--shard", a.shard,
                "K/N: run part K of N of the points (every N-th from the K-th) and write them as a part for "
                "ambient merge; in a Slurm array task the share comes from SLURM_ARRAY_TASK_ID/COUNT");
  return c;
}

CLI::App* addView(CLI::App& app, ViewArgs& a) {
  auto* c = app.add_subcommand("view", "Open a scene in an interactive window: play, scrub, edit, export");
  addSceneArgs(c, a);
  c->add_option("--width", a.width, "Window width (default 1280)")->check(CLI::Range(64, 16384));
  c->add_option("--height", a.height, "Window height (default 720)")->check(CLI::Range(64, 16384));
  c->add_flag("--paused", a.paused, "Start paused");
  c->add_option("--at", a.at, "Start at this simulated time, s (default 0)")->check(CLI::NonNegativeNumber);
  c->add_option("--exit-after", a.exit_after, "Close after this many seconds (for scripts and tests)")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--screenshot", a.screenshot, "On exit, write the last image the window showed (PNG)");
  c->footer("Keys and mouse:\n" + viewer::controlsHelp());
  return c;
}

CLI::App* addServe(CLI::App& app, ServeArgs& a) {
  auto* c = app.add_subcommand("serve", "The interactive session of `view` in a browser, rendered off-screen (headless machines)");
  addSceneArgs(c, a);
  c->add_option("--port", a.port, "TCP port (default 8080; 0 = any free port, printed)")->check(CLI::Range(0, 65535));
  c->add_option("--bind", a.bind, "Address to listen on (default 127.0.0.1: this machine only)");
  c->add_option("--token", a.token,
                "The access token (8-128 of A-Z a-z 0-9 - _; default: random). Other users see it in `ps`: "
                "prefer --token-file or AMBIENT_SERVE_TOKEN");
  c->add_option("--token-file", a.token_file, "Read the access token from the first line of this file");
  c->add_flag("--no-token", a.no_token, "Serve without an access token: anyone who reaches the port drives the session");
  c->add_option("--allow-origin", a.allow_origins,
                "Also accept pages of this origin (http[s]://host[:port], e.g. a reverse proxy's); repeatable");
  c->add_option("--allow-host", a.allow_hosts, "Also answer to this host name (a proxy's or an alias); repeatable");
  c->add_option("--out", a.out, "Directory of Save PNG / Render MP4 / Save as scene, offered as downloads (default ambient-serve)");
  c->add_option("--width", a.width, "Frame width until a page says its size (default 1280)")->check(CLI::Range(16, 4096));
  c->add_option("--height", a.height, "Frame height until a page says its size (default 720)")->check(CLI::Range(16, 4096));
  c->add_flag("--paused", a.paused, "Start paused");
  c->add_option("--at", a.at, "Start at this simulated time, s (default 0)")->check(CLI::NonNegativeNumber);
  c->add_option("--quality", a.quality, "JPEG quality of the frames, 10..100 (default 85)")->check(CLI::Range(10, 100));
  c->add_option("--exit-after", a.exit_after, "Stop after this many seconds (for scripts and tests)")
      ->check(CLI::NonNegativeNumber);
  c->footer("Open the printed URL in a browser (it holds the token; the page keeps it as a cookie);\n"
            "from another machine through an SSH tunnel:\n"
            "  ssh -L 8080:localhost:8080 cluster-node   (then open http://127.0.0.1:8080/)\n"
            "Every connected page sees and drives the same session (at most 8 at once).\n"
            "Frames are H.264 where the browser decodes it with WebCodecs, else JPEG; the page's\n"
            "?codec=jpeg|h264|auto chooses (default auto).\n"
            "Ctrl-C stops the server. Keys and mouse, as in the window:\n" + viewer::controlsHelp(false));
  return c;
}

CLI::App* addCompare(CLI::App& app, CompareArgs& a) {
  auto* c = app.add_subcommand("compare", "Compare two PNGs; exit 0 if they match within tolerance, 1 if not");
  c->add_option("expected", a.expected, "Reference PNG")->required();
  c->add_option("actual", a.actual, "PNG to check")->required();
  c->add_option("--diff", a.diff, "Write a difference image here");
  c->add_option("--max-abs", a.max_abs, "A pixel fails if a channel differs by more (default 2)");
  c->add_option("--max-fraction", a.max_fraction, "Images fail if more pixels fail (default 0.0005)");
  return c;
}

CLI::App* addBench(CLI::App& app, BenchArgs& a) {
  auto* c = app.add_subcommand("bench", "Benchmarks: print timings (never part of the tests)");
  const std::map<std::string, BenchWhat> whats = {{"all", BenchWhat::All},
                                                  {"render", BenchWhat::Render},
                                                  {"still", BenchWhat::Still},
                                                  {"sweep", BenchWhat::Sweep},
                                                  {"vortex", BenchWhat::Vortex},
                                                  {"view", BenchWhat::View},
                                                  {"soak", BenchWhat::Soak},
                                                  {"serve", BenchWhat::Serve}};
  c->add_option("what", a.what, "all | render | still | sweep | vortex | view | soak | serve (view, soak, serve: not part of all)")
      ->transform(CLI::CheckedTransformer(whats, CLI::ignore_case));
  c->add_option("--frames", a.frames, "Frames of the render benchmark (default 300)");
  c->add_option("--repeat", a.repeat, "Runs of the end-to-end and x264-alone timings; the best of each is kept, and each pair's ratio reported (default 3)")
      ->check(CLI::Range(1, 100));
  c->add_option("--width", a.width, "Width in px (default 1920)");
  c->add_option("--height", a.height, "Height in px (default 1080)");
  c->add_option("--scene", a.scene, "Scene to render (default: the default scene)");
  c->add_option("--preset", a.preset, "x264 preset (default veryfast)");
  c->add_option("--crf", a.crf, "x264 crf (default 20)");
  c->add_option("--video-seconds", a.video_s, "Soak benchmark: seconds of video (default 600)")
      ->check(CLI::Range(1.0, 3600.0));
  return c;
}

// `snapshot check` and `snapshot update`, sharing one SnapshotArgs
CLI::App* addSnapshot(CLI::App& app, SnapshotArgs& a) {
  auto* c = app.add_subcommand("snapshot", "Golden-image tests of your own scenes: check every case of a manifest, or update its goldens");
  c->require_subcommand(1);
  auto* check = c->add_subcommand("check", "Render every case and compare it with its golden; exit 0 if all pass, 1 if any fails, 2 for a bad manifest");
  auto* update = c->add_subcommand("update", "Render the cases and write their goldens; prints which are new, changed or unchanged");
  for (CLI::App* s : {check, update}) {
    s->add_option("manifest", a.manifest, "Manifest (.toml): [snapshot] dir, max_abs, max_fraction; [[case]] name, scene, at, width, height, set")
        ->required();
    s->add_option("--only", a.only, "These cases only (names; repeatable)")->take_all();
    s->add_option("-j,--jobs", a.jobs, "Worker processes (default: one per core)")->check(CLI::NonNegativeNumber);
  }
  check->add_option("--report", a.report, "Write an HTML report, DIR/index.html (self-contained), with the failures' images beside it");
  check->add_option("--junit", a.junit, "Write JUnit XML here (one testcase per case)");
  check->add_option("--out", a.out, "Directory of the failures' actual and diff images (default: the --report directory, else snapshot-out)");
  update->callback([&a] { a.update = true; });
  c->footer("A manifest:\n"
            "  [snapshot]\n"
            "  dir = \"snapshots\"        # goldens, relative to the manifest\n"
            "  max_abs = 2               # channel difference a pixel may have\n"
            "  max_fraction = 0.0005     # fraction of pixels allowed past it\n"
            "  [[case]]\n"
            "  name = \"passive_t12\"\n"
            "  scene = \"../scenes/beanie_passive.toml\"\n"
            "  at = 12.5\n"
            "  width = 640\n"
            "  height = 360\n"
            "  set = [\"platform.M=2\"]\n"
            "A case may loosen max_abs/max_fraction with a reason = \"...\".");
  return c;
}

// "did you mean" for a mistyped subcommand ("rendr") or option ("--widht") of the command line
// that CLI11 refused; empty when nothing is near enough
std::string suggestion(const CLI::App& app, int argc, char** argv) {
  if (argc < 2) return "";
  std::vector<std::string> names;
  const CLI::App* sub = nullptr;
  for (const CLI::App* c : app.get_subcommands({})) {
    names.push_back(c->get_name());
    if (c->get_name() == argv[1]) sub = c;
  }
  const std::string first = argv[1];
  if (!sub) {
    if (first.empty() || first[0] == '-') return "";
    const std::string hint = scene::suggestKey(first, names);
    return hint.empty() ? "" : "unknown command '" + first + "' (did you mean '" + hint + "'?)";
  }
  // the first --long word that is not one of the subcommand's options
  std::vector<std::string> options;
  for (const CLI::Option* o : sub->get_options())
    for (const std::string& n : o->get_lnames()) options.push_back("--" + n);
  for (int i = 2; i < argc; ++i) {
    std::string word = argv[i];
    if (word.rfind("--", 0) != 0) continue;
    word = word.substr(0, word.find('='));
    if (std::find(options.begin(), options.end(), word) != options.end()) continue;
    const std::string hint = scene::suggestKey(word, options);
    if (!hint.empty()) return "unknown option '" + word + "' (did you mean '" + hint + "'?)";
  }
  return "";
}

int fail(int code, const std::string& message) {
  std::fprintf(stderr, "ambient: %s\n", message.c_str());
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  tuneAllocator();  // big buffers in the heap, the heap on huge pages (allocator.h)
  CLI::App app{"ambient: agents coupled through an ambient medium, simulated and rendered headless"};
  app.set_version_flag("--version", std::string("ambient ") + AMBIENT_VERSION);
  app.require_subcommand(1);
  RenderArgs render;
  SimulateArgs simulate;
  SweepArgs sweep;
  CompareArgs compare;
  ViewArgs view;
  ServeArgs serve;
  BenchArgs bench;
  SceneKeysArgs scene_keys;
  SnapshotArgs snapshot;
  ConcatArgs concat;
  MergeArgs merge;
  ClusterArgs cluster;
  auto* c_render = addRender(app, render);
  auto* c_simulate = addSimulate(app, simulate);
  auto* c_sweep = addSweep(app, sweep);
  auto* c_view = addView(app, view);
  auto* c_serve = addServe(app, serve);
  auto* c_compare = addCompare(app, compare);
  auto* c_bench = addBench(app, bench);
  auto* c_scene_keys = addSceneKeys(app, scene_keys);
  auto* c_snapshot = addSnapshot(app, snapshot);
  auto* c_concat = addConcat(app, concat);
  auto* c_merge = addMerge(app, merge);
  auto* c_cluster = addCluster(app, cluster);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const std::string hint = e.get_exit_code() == 0 ? "" : suggestion(app, argc, argv);
    if (!hint.empty()) return fail(kBadInput, hint + "; see ambient " +
                                                  (argc > 1 && hint.rfind("unknown option", 0) == 0 ? std::string(argv[1]) + " " : "") +
                                                  "--help");
    const int code = app.exit(e);
    return code == 0 ? kOk : kBadInput;
  }

  installStopHandlers();  // SIGINT/SIGTERM stop every command cleanly (signals.h)
  try {
    if (c_render->parsed()) return runRender(render);
    if (c_simulate->parsed()) return runSimulate(simulate);
    if (c_sweep->parsed()) return runSweep(sweep);
    if (c_view->parsed()) return runView(view);
    if (c_serve->parsed()) return runServe(serve);
    if (c_compare->parsed()) return runCompare(compare);
    if (c_bench->parsed()) return runBench(bench);
    if (c_scene_keys->parsed()) return runSceneKeys(scene_keys);
    if (c_snapshot->parsed()) return runSnapshot(snapshot);
    if (c_concat->parsed()) return runConcat(concat);
    if (c_merge->parsed()) return runMerge(merge);
    if (c_cluster->parsed()) return runCluster(cluster);
  } catch (const sim::Stopped& e) {
    const char* name = e.signal() == SIGINT ? "SIGINT" : e.signal() == SIGTERM ? "SIGTERM" : "a signal";
    return fail(128 + e.signal(), std::string("stopped by ") + name + " before the output was complete; nothing written");
  } catch (const scene::SceneError& e) {
    return fail(kBadInput, e.what());
  } catch (const UsageError& e) {
    return fail(kBadInput, e.what());
  } catch (const OutputError& e) {
    return fail(kOutputFailed, e.what());
  } catch (const SimulationError& e) {
    return fail(kSimulationFailed, e.what());
  } catch (const image::ImageError& e) {
    return fail(c_compare->parsed() ? kBadInput : kOutputFailed, e.what());
  } catch (const render::RenderError& e) {
    return fail(kOutputFailed, std::string("rendering failed: ") + e.what());
  } catch (const output::EncodeError& e) {
    return fail(kOutputFailed, std::string("writing output failed: ") + e.what());
  } catch (const std::exception& e) {
    return fail(kOutputFailed, e.what());
  }
  return kOk;
}
