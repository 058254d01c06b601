// The session core's perturbations (perturb.h): drags, clicks and E recorded as [[event]]s.
#include <cmath>

#include "viewer/parameters.h"
#include "viewer/session_core.h"

namespace ambient::viewer {
namespace {

// the drag's spring force over [t, t + dt), clipped to the run; "" when there is nothing to record
std::string springForce(const PerturbDrag& d, double k, double t, double dt, double t_end) {
  dt = std::min(dt, t_end - t);
  const double fx = k * (d.x - d.body_x), fy = k * (d.y - d.body_y);  // N (the view frames translate only)
  if (!(dt > 0) || (fx == 0 && fy == 0)) return "";
  study::GrabTarget target;
  target.keys = d.keys;
  return study::forceEvent(target, t, dt, fx, fy);
}

}  // namespace

std::optional<std::array<double, 2>> SessionCore::viewPoint(float x, float y) const {
  // the picture's panel maps its viewport (px, y down) onto its world rect (y up)
  if (!shown_panel_) return std::nullopt;
  const viz::Panel& p = *shown_panel_;
  if (p.viewport.w <= 0 || p.viewport.h <= 0) return std::nullopt;
  return std::array<double, 2>{p.world.xmin + (x - p.viewport.x) / p.viewport.w * (p.world.xmax - p.world.xmin),
                               p.world.ymax - (y - p.viewport.y) / p.viewport.h * (p.world.ymax - p.world.ymin)};
}

std::optional<std::array<float, 2>> SessionCore::pixelOf(double x, double y) const {
  if (!shown_panel_) return std::nullopt;
  const viz::Panel& p = *shown_panel_;
  return std::array<float, 2>{float(p.viewport.x + (x - p.world.xmin) / (p.world.xmax - p.world.xmin) * p.viewport.w),
                              float(p.viewport.y + (p.world.ymax - y) / (p.world.ymax - p.world.ymin) * p.viewport.h)};
}

std::optional<study::RunSample> SessionCore::shownSampleData() const {
  std::optional<study::RunSample> out;
  history_.read([&](const HistoryData& h) {
    const long i = shown_sample_ - h.status.dropped;  // the samples before `dropped` are gone
    if (h.status.generation == shown_generation_ && i >= 0 && i < long(h.samples.size())) out = h.samples[i];
  });
  return out;
}

std::vector<study::GrabTarget> SessionCore::grabTargets() const {
  const auto s = shownSampleData();
  return s ? study::grabTargets(spec_, *s) : std::vector<study::GrabTarget>{};
}

std::optional<std::string> SessionCore::recordEvent(const std::string& table) { return recordEvents({table}); }

std::optional<std::string> SessionCore::recordEvents(const std::vector<std::string>& tables) {
  // the validator decides, as for an edit; then the run starts again with the events in it
  Edits next = edits_;
  for (const std::string& t : tables) next.append("event", t);
  const std::optional<std::string> refused = applyEdits(std::move(next), "", true);
  if (refused) message_ = *refused;
  return refused;
}

void SessionCore::clearEvents() {
  if (recordedEvents().empty()) return;
  Edits next = edits_;
  next.erase("event+");
  const std::optional<std::string> refused = applyEdits(std::move(next), "", true);
  message_ = refused ? *refused : "perturbations cleared";
}

std::optional<std::string> SessionCore::fireEjection() {
  if (!study::takesEvent(spec_, study::kEjectEvent)) {
    message_ = "this scene takes no ejections";
    return message_;
  }
  const auto refused = recordEvent(study::ejectionEvent(playback_->time(), perturb_.gamma, perturb_.alpha));
  if (!refused) message_ = "ejection recorded at t = " + formatNumber(playback_->time()) + " s";
  return refused;
}

bool SessionCore::perturbPress() {
  // a body under the pointer takes a spring; else the fluid takes a point circulation (on release)
  const auto p = viewPoint(mouse_x_, mouse_y_);
  const auto s = shownSampleData();
  if (!p || !s) return false;
  if (study::takesEvent(spec_, study::kPushEvent)) {
    const std::vector<study::GrabTarget> targets = study::grabTargets(spec_, *s);
    if (const study::GrabTarget* g = study::grabbed(targets, (*p)[0], (*p)[1])) {
      drag_ = PerturbDrag{g->label, g->keys, (*p)[0], (*p)[1], g->x, g->y, playback_->time(), {}};
      return true;
    }
  }
  if (study::takesDrop(spec_)) {
    fluid_press_ = std::array<float, 2>{mouse_x_, mouse_y_};
    return true;
  }
  return false;
}

void SessionCore::perturbTick() {
  // the interval just played, at the spring's pull at its start; a loop back starts afresh
  PerturbDrag& d = *drag_;
  const double now = playback_->time();
  if (now < d.t_start) d.t_start = now;
  if (now <= d.t_start) return;
  const std::string e = springForce(d, perturb_.stiffness, d.t_start, now - d.t_start, spec_.simulate.t_end);
  if (!e.empty()) d.events.push_back(e);
  d.t_start = now;
  for (const study::GrabTarget& g : grabTargets())
    if (g.label == d.target) d.body_x = g.x, d.body_y = g.y;
}

void SessionCore::perturbRelease() {
  if (fluid_press_) {
    // a click (not a drag) in the fluid: a point circulation there, now
    const std::array<float, 2> press = *fluid_press_;
    fluid_press_.reset();
    const auto p = viewPoint(mouse_x_, mouse_y_);
    const auto s = shownSampleData();
    if (!p || !s || std::hypot(mouse_x_ - press[0], mouse_y_ - press[1]) > 4) return;
    const auto w = study::viewToWorld(spec_, *s, (*p)[0], (*p)[1]);
    const double t = playback_->time();
    if (!recordEvent(study::dropEvent(spec_, t, w[0], w[1], perturb_.sign * perturb_.strength)))
      message_ = study::dropName(spec_) + " recorded at t = " + formatNumber(t) + " s";
    return;
  }
  // the drag's intervals, or one frame interval at the pull of the moment when nothing played
  PerturbDrag d = std::move(*drag_);
  drag_.reset();
  if (d.events.empty()) {
    const Timeline& tl = playback_->timeline();
    const std::string e = springForce(d, perturb_.stiffness, d.t_start, tl.t_end / (tl.frames - 1), tl.t_end);
    if (!e.empty()) d.events.push_back(e);
  }
  if (d.events.empty()) return;
  if (!recordEvents(d.events))
    message_ = "recorded a pull on the " + d.target + " (" + std::to_string(d.events.size()) + " force intervals)";
}

}  // namespace ambient::viewer
