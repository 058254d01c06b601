#pragma once
// Perturb: the session's settings for pushing the run about, MuJoCo-viewer style. Every
// perturbation is recorded as one of the scene's [[event]]s (study/perturb.h) and the run is
// simulated again from t = 0 with it, so the past replays exactly and "save as scene" keeps it.
//   - drag on a body the system offers (study::GrabTarget): a spring of `stiffness` N/m from the body's centre
//     to the pointer, recorded as piecewise-constant forces over the intervals played while
//     dragging (one frame interval when paused), applied when the button is released;
//   - click in the fluid: a point circulation sign·strength at the pointer;
//   - E: an ejection with (gamma, alpha).
#include <string>
#include <vector>

namespace ambient::viewer {

struct PerturbSettings {
  bool on = false;          // P: the left button perturbs instead of panning
  double stiffness = 5;     // N/m, the drag's spring
  double strength = 0.5;    // m²/s, a dropped circulation's |Γ|
  int sign = 1;             // +1 counter-clockwise, −1 clockwise
  double gamma = 1, alpha = 0;  // an ejection's Γ (m²/s) and α (rad, body frame)
};

// the drag in progress: what it holds and the force it has recorded so far
struct PerturbDrag {
  std::string target;             // the GrabTarget's label
  std::string keys;               // its [[event]] target keys
  double x = 0, y = 0;            // pointer, view frame, m
  double body_x = 0, body_y = 0;  // the body's centre at t_start, view frame, m
  double t_start = 0;             // s, start of the interval not yet recorded
  std::vector<std::string> events;  // the intervals recorded so far
};

}  // namespace ambient::viewer
