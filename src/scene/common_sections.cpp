// [scene], [simulate], [render], [view]: the sections every system shares.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <utility>

#include "scene/limits.h"
#include "scene/sections.h"
#include "scene/system_sections.h"

namespace ambient::scene {

void readScene(Section& top, SceneSpec& spec) {
  // [scene] picks the system, which decides the other sections
  Section s = top.table("scene");
  const std::vector<std::string> names = systemNames();
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "system = \"" : " or \"") + n + "\"";
  if (!s.present()) throw SceneError(top.where("scene") + ": missing [scene] section (with " + list + ")");
  spec.title = s.text("title", "");
  s.known({"description"});
  spec.system = s.choice("system", names.empty() ? "" : names.front(), names);  // the first registered by default
  s.finish();
  system(spec).read(top, spec);
  readSimulate(top, spec);
  readEvents(top, spec);
  readRender(top, spec);
  readView(top, spec);
  readSweep(top, spec);
  readFigure(top, spec);
}

void readSimulate(Section& top, SceneSpec& spec) {
  Section s = top.table("simulate");
  SimulateSpec& sim = spec.simulate;
  sim.t_end = s.number("t_end", sim.t_end, Range::Positive, kMaxSeconds);
  sim.rtol = s.number("rtol", sim.rtol, Range::Positive);
  sim.atol = s.number("atol", sim.atol, Range::Positive, kMaxAbsoluteTolerance);
  sim.max_steps = s.integer("max_steps", 5'000'000, 100, 2'000'000'000);
  if (sim.rtol >= 1) s.fail("rtol", "'rtol' in [simulate] must be < 1 (got " + std::to_string(sim.rtol) + ")");
  s.finish();
}

namespace {

// "3e+12": a count as a user reads it, without a 20-digit integer
std::string count(double n) {
  char buf[32];
  std::snprintf(buf, sizeof buf, n < 1e9 ? "%.0f" : "%.3g", n);
  return buf;
}

}  // namespace

void checkFrameCount(Section& top, const SceneSpec& spec) {
  // located at [render]'s keys, as when the section read them
  Section s = top.table("render");
  const RenderSpec& r = spec.render;
  const double seconds = r.duration > 0 ? r.duration : spec.simulate.t_end;
  const double frames = seconds * r.fps + 1;
  const std::string limit = std::to_string(kMaxFrames) + " frames ambient renders";
  if (frames > kMaxFrames) {
    if (r.duration > 0)
      s.fail("duration", "'duration' in [render] is " + count(r.duration) + " s: " + count(frames) +
                             " frames at " + count(r.fps) + " fps, more than the " + limit);
    s.fail("duration", "[simulate] t_end = " + count(seconds) + " s plays as " + count(frames) +
                           " frames at " + count(r.fps) + " fps, more than the " + limit +
                           ": set 'duration' in [render] (s of video)");
  }
  if (r.sweep_seconds * r.fps > kMaxFrames)
    s.fail("sweep_seconds", "'sweep_seconds' in [render] is " + count(r.sweep_seconds) + " s: " +
                                count(r.sweep_seconds * r.fps) + " frames per sweep value at " +
                                count(r.fps) + " fps, more than the " + limit);
}

void readRender(Section& top, SceneSpec& spec) {
  Section s = top.table("render");
  RenderSpec& r = spec.render;
  r.width = s.integer("width", r.width, 16, 8192);
  r.height = s.integer("height", r.height, 16, 8192);
  r.fps = s.number("fps", r.fps, Range::Positive, 240);
  r.duration = s.number("duration", r.duration, Range::NonNegative, kMaxSeconds);
  r.at = s.optionalNumber("at", Range::NonNegative, kMaxSeconds);
  r.crf = s.integer("crf", r.crf, 0, 51);
  r.preset = s.choice("preset", r.preset,
                      {"ultrafast", "superfast", "veryfast", "faster", "fast", "medium", "slow",
                       "slower", "veryslow"});
  r.msaa = s.integer("msaa", r.msaa, 0, 16);
  r.png = s.choice("png", "fast", {"fast", "small"}) == "small" ? PngLevel::Small : PngLevel::Fast;
  r.scale = s.number("scale", r.scale, Range::Positive, kMaxRenderScale);
  r.sweep_seconds = s.number("sweep_seconds", r.sweep_seconds, Range::Positive, kMaxSeconds);
  s.finish();
}

namespace {
// [view] follow: "all", or a subject the system reads (SystemSections::follow)
FollowSpec readFollow(Section& s, const SceneSpec& spec) {
  const std::string name = s.text("follow", "all");
  if (name == "all") return {};
  const SystemSections& sys = system(spec);
  if (sys.follow)
    if (const std::optional<FollowSpec> f = sys.follow(s, name, spec)) return *f;
  s.fail("follow", "follow = \"" + name + "\" in [view] is not a subject of " + spec.system + " scenes (" +
                       (sys.follow_hint.empty() ? "\"all\"" : sys.follow_hint) + ")");
  return {};
}

// every frame a registered system draws, in registration order ("world" first)
std::vector<std::string> allFrames() {
  std::vector<std::string> out;
  for (const std::string& name : systemNames())
    for (const std::string& f : findSystemSections(name)->frames)
      if (std::find(out.begin(), out.end(), f) == out.end()) out.push_back(f);
  return out;
}
}  // namespace

void readView(Section& top, SceneSpec& spec) {
  Section s = top.table("view");
  ViewSpec& v = spec.view;
  const std::string frame = s.choice("frame", "world", allFrames());
  // a frame the system's view does not implement is refused, not drawn as the world
  const std::vector<std::string>& frames = system(spec).frames;
  if (std::find(frames.begin(), frames.end(), frame) == frames.end()) {
    std::string list;
    for (const auto& f : frames) list += (list.empty() ? "" : ", ") + f;
    s.fail("frame", "frame = \"" + frame + "\" in [view] is not drawn for " + spec.system +
                        " scenes (their frames: " + list + ")");
  }
  v.frame = frame;
  const std::string camera = s.choice("camera", "group", {"group", "fit", "follow", "fixed"});
  v.camera.mode = camera == "follow" ? CameraMode::Follow
                  : camera == "fixed" ? CameraMode::Fixed
                  : camera == "fit"   ? CameraMode::Fit
                                      : CameraMode::Group;
  v.camera.follow = readFollow(s, spec);
  v.camera.smoothing = s.number("smoothing", v.camera.smoothing, Range::NonNegative, kMaxSeconds);
  // the smoothing in simulated seconds: [0, t_end] plays in `duration` seconds of video
  const double video_s = spec.render.duration > 0 ? spec.render.duration : spec.simulate.t_end;
  v.camera.smoothing_sim = v.camera.smoothing * spec.simulate.t_end / video_s;
  if (s.has("center")) {
    const std::vector<double> c = s.numbers("center", 2, 2, Range::Any, kMaxMagnitude);
    v.camera.center_x = c[0];
    v.camera.center_y = c[1];
  }
  v.camera.span = s.number("span", v.camera.span, Range::NonNegative, kMaxMagnitude);
  const std::vector<std::string> layers = s.texts("layers");
  const std::vector<std::string>& allowed = system(spec).layers;
  v.layers.listed = !layers.empty();
  for (const std::string& layer : layers) {
    if (std::find(allowed.begin(), allowed.end(), layer) != allowed.end()) {
      v.layers.set(layer);
      continue;
    }
    const std::string hint = suggestKey(layer, allowed);
    std::string list;
    for (const auto& a : allowed) list += " " + a;
    s.fail("layers", "unknown layer '" + layer + "' in [view] layers" +
                         (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                         "; layers of this system:" + list);
  }
  v.trail = s.number("trail", v.trail, Range::NonNegative, kMaxSeconds);
  v.ghosts = s.integer("ghosts", v.ghosts, 0, 1000);
  v.ghost_interval = s.number("ghost_interval", v.ghost_interval, Range::Positive, kMaxSeconds);
  v.overlay = s.boolean("overlay", v.overlay);
  v.background = s.color("background", v.background);
  v.platform = s.color("platform", v.platform);
  v.arrows_x = s.integer("arrows_x", v.arrows_x, 0, 400);
  v.arrows_y = s.integer("arrows_y", v.arrows_y, 0, 400);
  v.arrow_speed_color = s.boolean("arrow_speed_color", v.arrow_speed_color);
  v.streamlines = s.boolean("streamlines", v.streamlines);
  s.finish();
}

}  // namespace ambient::scene
