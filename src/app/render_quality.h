#pragma once
// One word for a video's size, rate and encoder effort (`ambient render --quality`), and the
// size and rate a GIF gets when none is given. Both become scene overrides ([render] keys),
// so the scene validates them as it does --set; explicit --width/--height/--fps/--crf/--preset
// win over them.
#include <string>
#include <vector>

#include "app/commands.h"

namespace ambient::app {

struct Quality {
  const char* name;
  int height;          // px; the width keeps the scene's aspect, rounded to even
  double fps;          // frames per second
  int crf;             // x264 constant rate factor (WebM maps it onto VP9's scale)
  const char* preset;  // x264 preset
  const char* use;     // what it is for, for --help and errors
};

// draft, talk, paper, in that order
const std::vector<Quality>& qualities();

// the [render] overrides of --quality `name` for a scene of scene_w x scene_h px, leaving out
// what `args` sets itself; throws UsageError naming the qualities for an unknown name
std::vector<std::string> qualityOverrides(const RenderArgs& args, int scene_w, int scene_h);

// a .gif without --width/--height/--fps/--quality: 640 px wide and at most 20 frames/s, a size
// a README or a slide holds (20 frames/s is a whole 5 cs GIF delay); {} for any other output
std::vector<std::string> gifOverrides(const RenderArgs& args, int scene_w, int scene_h, double scene_fps);

}  // namespace ambient::app
