// Choosing the animation for a scene's system.
#include "app/animation.h"

namespace ambient::app {

std::unique_ptr<Animation> makeBeanieAnimation(const scene::SceneSpec&, const Timeline&, int, int);
std::unique_ptr<Animation> makeVortexAnimation(const scene::SceneSpec&, const Timeline&, int, int);

std::unique_ptr<Animation> makeAnimation(const scene::SceneSpec& spec, const Timeline& timeline,
                                         int width, int height) {
  if (spec.system == scene::SystemKind::Vortex)
    return makeVortexAnimation(spec, timeline, width, height);
  return makeBeanieAnimation(spec, timeline, width, height);
}

}  // namespace ambient::app
