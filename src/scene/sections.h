#pragma once
// Section readers (internal to scene/): each fills its part of the SceneSpec and rejects
// unknown keys. readScene dispatches on [scene] system.
#include <optional>
#include <string>
#include <vector>

#include "scene/scene_spec.h"
#include "scene/toml_section.h"

namespace ambient::scene {

struct SystemSections;

void readScene(Section& top, SceneSpec& spec);
// the registered entry of spec.system (readScene validated the name)
const SystemSections& system(const SceneSpec& spec);
void readSimulate(Section& top, SceneSpec& spec);
void readEvents(Section& top, SceneSpec& spec);  // after readSimulate (times are checked)
void readRender(Section& top, SceneSpec& spec);
void readView(Section& top, SceneSpec& spec);
void readSweep(Section& top, SceneSpec& spec);
void readFigure(Section& top, SceneSpec& spec);
// [render]'s video (duration, or t_end when it is 0, times fps) and a --sweep value's frames
// (sweep_seconds times fps) within kMaxFrames; SpecUse::Frames documents only (load_scene.h)
void checkFrameCount(Section& top, const SceneSpec& spec);

}  // namespace ambient::scene
