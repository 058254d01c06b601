#pragma once
// Upper bounds on every size that multiplies into time or memory, checked up front by the
// validator (and by the CLI for its own options), so an absurd value is refused with a message
// naming the key and the limit instead of running for hours or exhausting memory. Every number
// of a scene has an upper bound too (the key table's limits, scene_keys.cpp): what is drawn goes
// through float (|x| < 3.4e38) and into pixel sizes, so no accepted value may overflow there.
namespace ambient::scene {

// any simulated time or span, s (11.6 days): [simulate] t_end, [render] at, event and
// schedule times, trails, smoothing
constexpr double kMaxSeconds = 1e6;
// any other quantity without a bound of its own (positions m, velocities, masses, inertias,
// springs, gains, forces, circulations, angles rad): far beyond a physical scene of ambient's,
// and small enough that their products stay finite in float
constexpr double kMaxMagnitude = 1e6;
// [render] scale: line widths and text, 1 = 1080p
constexpr double kMaxRenderScale = 20;
// [body] R, m: the default m = π R² (neutrally buoyant) of the largest R is within the mass bound
constexpr double kMaxBodyRadius = 1e3;
constexpr double kMaxBodyMass = 1e7;
// [simulate] atol, absolute error per component (kg, m, s, rad)
constexpr double kMaxAbsoluteTolerance = 1;
// [[figure.panel]] xlim, ylim: axis ranges of plotted data
constexpr double kMaxPlotValue = 1e30;
// [figure] width_in, height_in (the size in px is bounded by the 8192 px of an image too)
constexpr double kMaxFigureInches = 100;

// frames of one video or PNG sequence (55 min at 30 fps, 28 min at 60); the animation keeps
// 4 trail samples per frame, so this also bounds its memory
constexpr long kMaxFrames = 100'000;
// values of one [sweep]: each is a whole run
constexpr long kMaxSweepPoints = 10'000;
// runs of one figure panel's family ('values')
constexpr long kMaxFamilyRuns = 1'000;
// point sources of an N-body system: each step costs N² interactions, so a few thousand keep a
// step (and so the reaction to a stop request) well under a second: initial entries, and
// ejections (count, or schedule entries), each of which adds a pair
constexpr long kMaxInitialVortices = 2'000;
constexpr int kMaxEjections = 2'000;
// [[event]] entries of one scene (each force switch restarts the integrator twice)
constexpr long kMaxEvents = 10'000;
// rows of one `ambient simulate` table (about 2 GB of CSV for a two-agent scene)
constexpr long kMaxCsvRows = 10'000'000;

}  // namespace ambient::scene
