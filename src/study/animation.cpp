// The animations of the built-in systems (their traits: builtin_traits.h); makeAnimation asks
// the scene's system (system.h).
#include "study/animation.h"

#include "study/builtin_systems.h"
#include "study/builtin_traits.h"
#include "study/grid_animation.h"

namespace ambient::study {

std::unique_ptr<Animation> makeBeanieAnimation(const scene::SceneSpec& spec, const Timeline& tl, int w, int h) {
  return std::make_unique<GridAnimation<BeanieSystem>>(spec, tl, w, h);
}

std::unique_ptr<Animation> makeVortexAnimation(const scene::SceneSpec& spec, const Timeline& tl, int w, int h) {
  return std::make_unique<GridAnimation<VortexSystem>>(spec, tl, w, h);
}

std::unique_ptr<Animation> makeAnimation(const scene::SceneSpec& spec, const Timeline& timeline,
                                         int width, int height) {
  return systemOf(spec).animation(spec, timeline, width, height);
}

}  // namespace ambient::study
