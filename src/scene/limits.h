#pragma once
// Upper bounds on every size that multiplies into time or memory, checked up front by the
// validator (and by the CLI for its own options), so an absurd value is refused with a message
// naming the key and the limit instead of running for hours or exhausting memory.
namespace ambient::scene {

// frames of one video or PNG sequence (55 min at 30 fps, 28 min at 60); the animation keeps
// 4 trail samples per frame, so this also bounds its memory
constexpr long kMaxFrames = 100'000;
// values of one [sweep]: each is a whole run
constexpr long kMaxSweepPoints = 10'000;
// runs of one figure panel's family ('values')
constexpr long kMaxFamilyRuns = 1'000;
// point vortices: each step costs (vortices)² interactions, so a few thousand keep a step (and
// so the reaction to a stop request) well under a second: initial [[vortex]] entries, and
// ejections (count, or schedule entries), each of which adds a pair
constexpr long kMaxInitialVortices = 2'000;
constexpr int kMaxEjections = 2'000;
// [[event]] entries of one scene (each force switch restarts the integrator twice)
constexpr long kMaxEvents = 10'000;
// rows of one `ambient simulate` table (about 2 GB of CSV for a two-beanie scene)
constexpr long kMaxCsvRows = 10'000'000;

}  // namespace ambient::scene
