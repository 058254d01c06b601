// The start-up registration of every system in src/systems/: one line a system.
#include "systems/systems.h"

namespace ambient::systems {

void registerAll() {
  registerBeanie();
  registerVortex();
  registerSleigh();
}

namespace {
// at start-up, before main (ambient_systems is linked whole, so this object is always in)
const bool registered = (registerAll(), true);
}  // namespace

}  // namespace ambient::systems
