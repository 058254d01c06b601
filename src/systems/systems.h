#pragma once
// The systems ambient ships, one folder each (src/systems/<name>/). Each registers itself with
// the study layer's registry (study/system.h) at start-up, in the order systems.cpp lists them
// (the first is a scene's default); a program or test that links ambient_systems has them all.
namespace ambient::systems {

void registerBeanie();
void registerVortex();
void registerSleigh();

// every system of src/systems/, in order; called once at start-up (systems.cpp)
void registerAll();

}  // namespace ambient::systems
