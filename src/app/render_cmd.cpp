// `ambient render`: scene -> frames -> PNG still, PNG sequence or MP4, through the study
// layer's pipeline (pipeline/pipeline.h), with a progress bar, signals and thread priorities.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <functional>
#include <sstream>
#include <thread>
#include <sys/resource.h>
#include <unistd.h>

#include "app/commands.h"
#include "app/errors.h"
#include "app/progress.h"
#include "app/render_quality.h"
#include "app/signals.h"
#include "scene/load_scene.h"
#include "study/animation.h"
#include "study/figure.h"
#include "study/output_path.h"
#include "pipeline/pipeline.h"
#include "study/sweep_animation.h"
#include "output/video_sink.h"
#include "vector/figure_writer.h"

namespace ambient::app {
using namespace ambient::study;
namespace {

enum class OutputKind { Still, Sequence, Video, Vector };

OutputKind outputKind(const std::string& path) {
  auto ends = [&](const char* s) {
    const std::string e(s);
    return path.size() >= e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0;
  };
  if (ends("/")) return OutputKind::Sequence;
  if (output::videoFormatOf(path)) return OutputKind::Video;
  if (ends(".png")) return OutputKind::Still;
  if (vector::vectorFormatOf(path)) return OutputKind::Vector;
  throw UsageError("cannot tell what to write from '" + path +
                   "': use a .mp4, .gif, .webm or .mov video, a .png still, a .pdf or .svg figure, or a "
                   "directory ending in '/'");
}

const std::vector<std::string> kPresets = {"ultrafast", "superfast", "veryfast", "faster", "fast",
                                           "medium", "slow", "slower", "veryslow"};

// command-line render options become scene overrides, so the scene validates them too
std::vector<std::string> overridesFor(const RenderArgs& a) {
  if (!a.preset.empty() && std::find(kPresets.begin(), kPresets.end(), a.preset) == kPresets.end()) {
    const std::string hint = scene::suggestKey(a.preset, kPresets);
    throw UsageError("--preset " + a.preset + ": not an x264 preset" +
                     (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                     "; presets: ultrafast superfast veryfast faster fast medium slow slower veryslow");
  }
  std::vector<std::string> sets = a.sets;
  if (a.width) sets.push_back("render.width=" + std::to_string(*a.width));
  if (a.height) sets.push_back("render.height=" + std::to_string(*a.height));
  if (a.fps) sets.push_back("render.fps=" + std::to_string(*a.fps));
  if (a.crf) sets.push_back("render.crf=" + std::to_string(*a.crf));
  if (!a.preset.empty()) sets.push_back("render.preset=\"" + a.preset + "\"");
  return sets;
}

// the validated spec; an error about a value that a render option set names that option
// ("--width 0: ..."), not the --set it became. --quality and a GIF's defaults go first, so
// that the user's own --set and options win.
scene::SceneSpec specFor(const scene::SceneDocument& doc, const RenderArgs& a) {
  try {
    std::vector<std::string> sets = overridesFor(a);
    if (!a.quality.empty() || output::videoFormatOf(a.output) == output::VideoFormat::Gif) {
      const scene::SceneSpec base = doc.spec(sets);
      const int w = base.render.width, h = base.render.height;
      std::vector<std::string> first = qualityOverrides(a, w, h);
      for (std::string& s : gifOverrides(a, w, h, base.render.fps)) first.push_back(std::move(s));
      sets.insert(sets.begin(), first.begin(), first.end());
    }
    return doc.spec(sets);
  } catch (const scene::SceneError& e) {
    std::string message = e.what();
    const std::pair<const char*, bool> given[] = {{"width", a.width.has_value()},
                                                  {"height", a.height.has_value()},
                                                  {"fps", a.fps.has_value()},
                                                  {"crf", a.crf.has_value()},
                                                  {"preset", !a.preset.empty()}};
    for (const auto& [option, typed] : given) {
      if (!typed) continue;
      const std::string set = std::string("--set render.") + option + "=";
      if (message.rfind(set, 0) != 0) continue;
      std::string value = message.substr(set.size(), message.find(':') - set.size());
      if (value.size() > 1 && value.front() == '"') value = value.substr(1, value.size() - 2);
      message = std::string("--") + option + " " + value + message.substr(message.find(':'));
      break;
    }
    throw scene::SceneError(message);
  }
}

// "A:B", "A:" or ":B" -> [first, last) within [0, frames)
std::pair<int, int> frameRange(const std::string& text, int frames) {
  if (text.empty()) return {0, frames};
  const size_t colon = text.find(':');
  if (colon == std::string::npos) throw UsageError("--frames expects A:B (got '" + text + "')");
  try {
    const std::string a = text.substr(0, colon), b = text.substr(colon + 1);
    const int first = a.empty() ? 0 : std::stoi(a);
    const int last = b.empty() ? frames : std::stoi(b);
    if (!a.empty() && !b.empty() && first >= last)
      throw UsageError("--frames " + text + " is reversed or empty: A:B renders frames A..B-1, so A "
                       "must be less than B (e.g. --frames " + b + ":" + a + ")");
    if (first < 0 || last > frames || first >= last)
      throw UsageError("--frames " + text + " is outside the scene's 0:" + std::to_string(frames) +
                       " frames");
    return {first, last};
  } catch (const std::logic_error&) {
    throw UsageError("--frames expects whole numbers A:B (got '" + text + "')");
  }
}

// a [figure] scene's still: plots and snapshots at the figure's size (--width rescales the dpi)
void renderFigure(const scene::SceneDocument& doc, scene::SceneSpec spec, const RenderArgs& args) {
  scene::FigureSpec& fig = spec.figure;
  if (args.width) fig.dpi = *args.width / fig.width_in;
  else if (args.height) fig.dpi = *args.height / fig.height_in;
  std::vector<FigureRow> rows;
  const viz::Frame frame = buildFigure(doc, args.sets, spec, args.data.empty() ? nullptr : &rows);
  if (vector::vectorFormatOf(args.output)) {
    makeParentDirectories(args.output);
    vector::writeVectorFigure(frame, fig.dpi, args.output);  // the same frame as paths and text
  } else {
    pipeline::writeStill(frame, spec.render.msaa, args.output);
  }
  if (!args.data.empty()) writeFigureData(args.data, rows);
}

void renderStill(const scene::SceneSpec& spec, const RenderArgs& args) {
  const Timeline tl = Timeline::of(spec);
  const double t = args.at.value_or(spec.render.at.value_or(spec.simulate.t_end));
  auto anim = makeAnimation(spec, tl, spec.render.width, spec.render.height);
  anim->prepare(std::max(t, tl.t_end));
  pipeline::writeStill(anim->frameAt(t), spec.render.msaa, args.output);
}

// a lower scheduling priority (nice +5) for the calling thread only, for the rest of its life
// (without privileges it cannot be raised again); best effort
void yieldToEncoder() { setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), 5); }

// Frames [first, last) of `total` (--frames) through the pipeline (pipeline/pipeline.h), with a
// progress bar, stopping on a signal.
int renderFrames(const scene::SceneSpec& spec, const RenderArgs& args, OutputKind kind, int total,
                 const std::function<viz::Frame(int)>& frameAt) {
  const auto [first, last] = frameRange(args.frames, total);
  pipeline::PipelineJob job;
  // while x264 keeps both cores busy, llvmpipe rasterizing on this thread (no rasterizer
  // threads to hand work to) costs the least CPU; a user's LP_NUM_THREADS still wins
  job.rasterizer_threads = kind == OutputKind::Video && spec.render.msaa == 0 ? 0 : -1;
  job.output = kind == OutputKind::Video ? pipeline::FrameOutput::Video : pipeline::FrameOutput::Sequence;
  job.path = args.output;
  job.transparent = args.transparent;
  job.first = first;
  job.last = last;
  job.frameAt = frameAt;
  Progress progress("rendering", last - first, args.quiet);
  pipeline::PipelineHooks hooks;
  hooks.stop = [] { return stopRequested(); };
  hooks.progress = [&](long written) { progress.update(written); };
  // the encoder thread's libx264 calls are the video's serial path (x264's lookahead runs
  // there); drawing and simulating have slack, so they yield the cores to it when contended
  hooks.tune_thread = yieldToEncoder;
  const pipeline::PipelineResult r = pipeline::runPipeline(spec.render, job, hooks);
  progress.finish();
  if (r.written == 0) return r.stopped ? 128 + stopSignal() : kOk;
  if (r.stopped) {
    note(false, "interrupted: " + args.output + " holds the first " + std::to_string(r.written) +
                    " of " + std::to_string(last - first) + " frames");
    return 128 + stopSignal();
  }
  return kOk;
}

// the scene's animation over [0, t_end]; frames before --frames A need no picture (the
// animation records every trail sample up to the first time it is asked for)
int renderAnimation(const scene::SceneSpec& spec, const RenderArgs& args, OutputKind kind) {
  const Timeline tl = Timeline::of(spec);
  auto anim = makeAnimation(spec, tl, spec.render.width, spec.render.height);
  anim->prepare(tl.t_end);
  return renderFrames(spec, args, kind, tl.frames, [&](int i) { return anim->frameAt(tl.frameTime(i)); });
}

// --sweep: every sweep value's run beside the growing response curve (sweep_animation.h)
int renderSweep(const scene::SceneDocument& doc, const scene::SceneSpec& spec, const RenderArgs& args,
                OutputKind kind) {
  if (!spec.sweep.present) throw UsageError("--sweep: " + args.scene + " has no [sweep] section");
  if (args.at) throw UsageError("--at does not apply to --sweep (a still shows the last sweep value at t_end)");
  if (!args.data.empty()) throw UsageError("--data writes a figure's data: render the [figure] without --sweep");
  if (kind == OutputKind::Still && !args.frames.empty())
    throw UsageError("--frames applies to videos and PNG sequences, not a .png still");
  std::unique_ptr<SweepAnimation> sweep_ptr;
  {
    Progress progress("sweep", static_cast<long>(spec.sweep.values.size()), args.quiet);
    sweep_ptr = std::make_unique<SweepAnimation>(doc, overridesFor(args), spec,
                                                 [&](long done, long) { progress.update(done); });
    progress.finish();
  }
  SweepAnimation& sweep = *sweep_ptr;
  if (kind != OutputKind::Still)
    return renderFrames(spec, args, kind, sweep.frames(), [&](int i) { return sweep.frameAt(i); });
  // a still: the last frame, the whole curve beside the last value's run at t_end
  pipeline::writeStill(sweep.frameAt(sweep.frames() - 1), spec.render.msaa, args.output);
  return kOk;
}

std::string formatSeconds(double t) {
  std::ostringstream s;
  s << t;
  return s.str();
}

// options that would otherwise be accepted and ignored, or quietly reinterpreted
void checkStillOptions(const scene::SceneSpec& spec, const RenderArgs& args, OutputKind kind) {
  if (args.at) {
    const std::string at = "--at " + formatSeconds(*args.at);
    if (!(*args.at >= 0)) throw UsageError(at + ": the simulated time must be >= 0 s");
    if (*args.at > spec.simulate.t_end)
      throw UsageError(at + ": after the scene's end, t_end = " + formatSeconds(spec.simulate.t_end) +
                       " s (simulate longer with --set simulate.t_end=" + formatSeconds(*args.at) + ")");
  }
  // a [figure] drawn to a .png, .pdf or .svg
  const bool figure = (kind == OutputKind::Still || kind == OutputKind::Vector) && spec.figure.present &&
                      !args.at && !args.sweep;
  if (!args.data.empty() && kind == OutputKind::Still && !args.sweep && !figure)
    throw UsageError("--data writes the data of a [figure]: " +
                     (spec.figure.present ? "without --at (which draws the system at one time)"
                                          : args.scene + " has no [figure] section (for the run's data use "
                                                         "ambient simulate --csv)"));
  // both sizes are honoured when they keep the figure's aspect (to a pixel), else refused
  if (figure && args.width && args.height &&
      std::abs(*args.width - *args.height * spec.figure.width_in / spec.figure.height_in) > 1)
    throw UsageError("--width " + std::to_string(*args.width) + " --height " + std::to_string(*args.height) +
                     ": a [figure] keeps the aspect of its width_in x height_in (" +
                     formatSeconds(spec.figure.width_in) + " x " + formatSeconds(spec.figure.height_in) +
                     " in): give --width or --height alone, or both in that aspect (or set "
                     "figure.width_in/height_in)");
}

// --transparent: the scene's background colour with alpha 0, for outputs that keep alpha
void leaveOutBackground(scene::SceneSpec& spec, const RenderArgs& args, OutputKind kind) {
  const auto format = output::videoFormatOf(args.output);
  if (kind == OutputKind::Video && !output::videoFormatHasAlpha(*format))
    throw UsageError(std::string("--transparent: ") + output::videoFormatName(*format) +
                     " has no alpha channel; write a .webm or .mov video, a .png still or a PNG sequence "
                     "(a directory ending in '/')");
  // a [figure] scene's .png is its figure; its videos draw the system
  const bool figure = kind == OutputKind::Still && spec.figure.present && !args.at && !args.sweep;
  if (kind == OutputKind::Vector || figure || args.sweep)
    throw UsageError("--transparent leaves out the background of the system's view; a [figure] or a --sweep "
                     "keeps its panels' backgrounds (for a figure's still use --at T, which draws the system)");
  spec.view.background.a = 0;
}

}  // namespace

int runRender(const RenderArgs& args) {
  const OutputKind kind = outputKind(args.output);
  const scene::SceneDocument doc(args.scene, scene::SpecUse::Frames);
  scene::SceneSpec spec = specFor(doc, args);
  if (args.transparent) leaveOutBackground(spec, args, kind);
  // yuv420p (and ProRes' 4:2:2) needs even sizes: round up and say so
  const auto format = output::videoFormatOf(args.output);
  if (kind == OutputKind::Video && format != output::VideoFormat::Gif &&
      (spec.render.width % 2 || spec.render.height % 2)) {
    const int w = spec.render.width + spec.render.width % 2;
    const int h = spec.render.height + spec.render.height % 2;
    note(args.quiet, std::string(output::videoFormatName(*format)) + " needs even dimensions: rendering " + std::to_string(w) + "x" +
                         std::to_string(h) + " instead of " + std::to_string(spec.render.width) +
                         "x" + std::to_string(spec.render.height));
    spec.render.width = w;
    spec.render.height = h;
  }
  checkStillOptions(spec, args, kind);
  if (kind == OutputKind::Vector) {
    // a .pdf/.svg is a [figure] drawn as paths and text; the other pictures are raster only
    if (!spec.figure.present)
      throw UsageError(args.scene + " has no [figure] section: .pdf and .svg are for figures; "
                       "render this scene to a .png still or a .mp4 video");
    if (args.sweep || args.at || !args.frames.empty())
      throw UsageError(std::string(args.sweep ? "--sweep" : args.at ? "--at" : "--frames") +
                       " does not apply to a .pdf or .svg figure (use a .png or .mp4)");
    renderFigure(doc, spec, args);
    return kOk;
  }
  if (args.sweep) return renderSweep(doc, spec, args, kind);
  if (kind == OutputKind::Still) {
    if (!args.frames.empty()) throw UsageError("--frames applies to videos and PNG sequences, not a .png still");
    // a [figure] scene renders its figure; --at T asks for the picture of the system instead
    if (spec.figure.present && !args.at) renderFigure(doc, spec, args);
    else renderStill(spec, args);
    return kOk;
  }
  if (!args.data.empty()) throw UsageError("--data writes a figure's data: render the [figure] to a .png");
  if (args.at) throw UsageError("--at applies to a .png still; for a part of a video use --frames A:B");
  return renderAnimation(spec, args, kind);
}

}  // namespace ambient::app
