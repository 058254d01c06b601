// makeAnimation asks the scene's system (system.h; a traits system's is a GridAnimation,
// system_traits.h).
#include "study/animation.h"

#include "study/system.h"

namespace ambient::study {

std::unique_ptr<Animation> makeAnimation(const scene::SceneSpec& spec, const Timeline& timeline,
                                         int width, int height) {
  return systemOf(spec).animation(spec, timeline, width, height);
}

}  // namespace ambient::study
