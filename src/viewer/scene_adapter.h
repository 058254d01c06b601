#pragma once
// The viewer's names for what it needs of a system: the study layer's stepped run, its
// plain-data samples (time, the `ambient simulate` row, the system's own state) and the pictures
// drawn from a history of them (study/stepped_run.h). The viewer registers nothing: any system
// registered with the study layer (study/system.h) can be viewed.
#include <memory>
#include <string>
#include <vector>

#include "scene/scene_spec.h"
#include "study/stepped_run.h"
#include "study/timeline.h"

namespace ambient::viewer {

using Timeline = study::Timeline;
using Sample = study::RunSample;
using Stepper = study::SteppedRun;
using Picture = study::SamplePictures;

inline double sampleTime(const Sample& s) { return s.t; }
inline std::unique_ptr<Stepper> makeStepper(const scene::SceneSpec& spec) { return study::makeSteppedRun(spec); }
inline std::unique_ptr<Picture> makePicture(const scene::SceneSpec& spec, int width, int height) {
  return study::makeSamplePictures(spec, width, height);
}
// the names of each sample's row (the columns of `ambient simulate --csv`)
inline std::vector<std::string> diagnosticColumns(const scene::SceneSpec& spec) { return study::sampleColumns(spec); }

}  // namespace ambient::viewer
