// --quality presets and a GIF's default size (render_quality.h).
#include "app/render_quality.h"

#include <cmath>

#include "app/errors.h"
#include "output/video_sink.h"

namespace ambient::app {
namespace {

// length x num / den, rounded to even: the other side of a frame that keeps the scene's aspect
int evenScaled(int length, int num, int den) {
  const long v = std::lround(static_cast<double>(length) * num / den / 2.0) * 2;
  return static_cast<int>(v < 2 ? 2 : v);
}

std::string number(double v) {
  std::string s = std::to_string(v);
  s.erase(s.find_last_not_of('0') + 1);
  if (s.back() == '.') s.pop_back();
  return s;
}

}  // namespace

const std::vector<Quality>& qualities() {
  static const std::vector<Quality> q = {
      {"draft", 540, 24, 28, "ultrafast", "quick looks: 540p, 24 frames/s, fast to make"},
      {"talk", 1080, 30, 18, "medium", "slides and talks: 1080p, 30 frames/s"},
      {"paper", 2160, 60, 16, "slow", "supplementary material: 4K, 60 frames/s"},
  };
  return q;
}

std::vector<std::string> qualityOverrides(const RenderArgs& a, int scene_w, int scene_h) {
  if (a.quality.empty()) return {};
  const Quality* q = nullptr;
  std::string names;
  for (const Quality& c : qualities()) {
    if (a.quality == c.name) q = &c;
    names += std::string(names.empty() ? "" : ", ") + c.name + " (" + c.use + ")";
  }
  if (q == nullptr) throw UsageError("--quality " + a.quality + ": not a quality; qualities: " + names);
  std::vector<std::string> sets;
  // the size: the preset's height at the scene's aspect, unless --width or --height is given
  if (!a.width && !a.height) {
    sets.push_back("render.height=" + std::to_string(q->height));
    sets.push_back("render.width=" + std::to_string(evenScaled(q->height, scene_w, scene_h)));
  }
  if (!a.fps) sets.push_back("render.fps=" + number(q->fps));
  if (!a.crf) sets.push_back("render.crf=" + std::to_string(q->crf));
  if (a.preset.empty()) sets.push_back(std::string("render.preset=\"") + q->preset + "\"");
  return sets;
}

std::vector<std::string> gifOverrides(const RenderArgs& a, int scene_w, int scene_h, double scene_fps) {
  if (output::videoFormatOf(a.output) != output::VideoFormat::Gif || !a.quality.empty()) return {};
  std::vector<std::string> sets;
  if (!a.width && !a.height && scene_w > 640) {
    sets.push_back("render.width=640");
    sets.push_back("render.height=" + std::to_string(evenScaled(640, scene_h, scene_w)));
  }
  if (!a.fps && scene_fps > 20) sets.push_back("render.fps=20");
  return sets;
}

}  // namespace ambient::app
