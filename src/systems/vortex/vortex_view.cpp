// Cylinder + point vortices: flow field, trails, vortices, body, path.
#include "systems/vortex/vortex_view.h"

#include <algorithm>
#include <cmath>

#include "systems/vortex/flow_field.h"
#include "viz/shapes.h"
#include "viz/style.h"

namespace ambient::viz {

void VortexExtents::add(double t, const sim::VortexState& s) {
  const double cx = s.centre().real(), cy = s.centre().imag(), R = s.radius();
  body.add(cx, cy);
  VortexPlaces at{t, cx, cy, R, {}};
  for (int k = 0; k < s.size(); ++k)
    if (std::hypot(s.x()[k] - cx, s.y()[k] - cy) <= kNearRadii * R) at.near.add(s.x()[k], s.y()[k]);
  places.push_back(at);
}

VortexView::VortexView(const scene::ViewSpec& view, const sim::EjectionSpec& ejection,
                       std::string title, double scale, int width, int height)
    : view_(view), ejection_(ejection), title_(std::move(title)), width_(width), height_(height),
      body_frame_(view.frame == "body") {
  pt_ = scaleFor(height, scale).px_per_pt;
}

bool VortexView::layer(const std::string& l) const {
  // by default every layer; streamlines and the colour bar when their options ask
  if (!view_.layers.listed) {
    if (l == "streamlines") return view_.streamlines;
    if (l == "colorbar") return view_.arrow_speed_color;
    return true;
  }
  return view_.layers.has(l);
}

void VortexView::setExtents(const VortexExtents& e) {
  // the track takes the places it has not seen (a viewer's run grows); another run starts anew
  const bool same_run = tracked_ <= e.places.size() &&
                        (tracked_ == 0 || e.places[tracked_ - 1].t == extents_.places[tracked_ - 1].t);
  if (!same_run) {
    track_.clear();
    tracked_ = 0;
  }
  extents_ = e;
  for (; tracked_ < extents_.places.size(); ++tracked_)
    track_.add(extents_.places[tracked_].t, subject(extents_.places[tracked_]));
  track_.solve(view_.camera.smoothing_sim);
}

Extent VortexView::subject(const VortexPlaces& at) const {
  // the cylinder with a radius of flow around it, and (all) the vortices near it with room for
  // their discs; the body frame puts the cylinder at the origin
  const double sx = body_frame_ ? at.cx : 0, sy = body_frame_ ? at.cy : 0;
  Extent e;
  e.add(at.cx - sx, at.cy - sy, 2 * at.radius);
  if (view_.camera.follow.target == "all" && at.near.valid()) {
    e.add(at.near.xmin - sx, at.near.ymin - sy, 0.3 * at.radius);
    e.add(at.near.xmax - sx, at.near.ymax - sy, 0.3 * at.radius);
  }
  return e;
}

Vec2 VortexView::toView(double x, double y, const sim::VortexState& s) const {
  // the body frame translates with the body (it does not rotate)
  if (body_frame_) return {float(x - s.centre().real()), float(y - s.centre().imag())};
  return {float(x), float(y)};
}

namespace {

// the body's centre in samples [0, last), world
std::vector<Vec2> bodyPath(const VortexHistory& h, size_t last) {
  std::vector<Vec2> path;
  path.reserve(last);
  for (size_t i = 0; i < last; ++i)
    path.push_back({float(h[i].state.centre().real()), float(h[i].state.centre().imag())});
  return path;
}

}  // namespace

WorldRect VortexView::camera(double t, const sim::VortexState& s, double aspect) const {
  const double R = s.radius();
  const scene::CameraSpec& v = view_.camera;
  const double span = v.span > 0 ? v.span : 0;
  if (v.mode == scene::CameraMode::Fixed)
    return body_frame_ ? centredRect(0, 0, span > 0 ? span : 10 * R, aspect)
                       : centredRect(v.center_x, v.center_y, span > 0 ? span : 10 * R, aspect);
  if (v.mode == scene::CameraMode::Fit) {
    if (body_frame_) return centredRect(0, 0, span > 0 ? span : 10 * R, aspect);
    // the body's whole path with room for the flow around it
    Extent e = extents_.body;
    e.add(s.centre().real(), s.centre().imag());
    e.add(Extent{e.xmin - 3 * R, e.xmax + 3 * R, e.ymin - 3 * R, e.ymax + 3 * R});
    return fitRect(e, aspect, 0.0, span > 0 ? span : 8 * R);
  }
  // group and follow: the smoothed track of the run, or this state alone without a pre-pass
  CameraTrack alone;
  const CameraTrack* track = &track_;
  if (track_.empty()) {
    VortexExtents here;
    here.add(t, s);
    alone.add(t, subject(here.places.front()));
    alone.solve(0);
    track = &alone;
  }
  constexpr double kMargin = 0.08;  // of the subject's size, on every side
  const double least = span > 0 ? span : 6 * R;
  if (v.mode == scene::CameraMode::Group) return track->rect(t, aspect, kMargin, least);
  const Vec2 c = track->centre(t);
  return centredRect(c.x, c.y, span > 0 ? span : std::max(least, track->largestSpan(aspect, kMargin)), aspect);
}

void VortexView::drawFlow(Panel& p, const sim::VortexState& s) const {
  // unit arrows of the inertial flow (relative to the body in the body frame)
  const std::complex<double> shift = body_frame_ ? s.centre() : 0.0;
  const std::complex<double> U = body_frame_ ? s.bodyVelocity() : 0.0;
  const double R = s.radius();
  ArrowGridOptions o;
  const double aspect = double(p.viewport.w) / p.viewport.h;
  o.nx = view_.arrows_x;
  o.ny = view_.arrows_y > 0 ? view_.arrows_y : std::max(1, int(std::lround(o.nx / aspect)));
  o.speed_color = view_.arrow_speed_color;
  o.shaft_px = 1.8f * pt_;
  o.head_px = 8.0f * pt_;
  const auto velocity = [&](std::complex<double> z) { return s.fluidVelocity(z + shift) - U; };
  const auto inside = [&](std::complex<double> z) { return std::abs(z + shift - s.centre()) < 1.04 * R; };
  speed_range_ = addArrowGrid(p.items, p.world, velocity, inside, o);
  if (layer("streamlines")) {
    const auto psi = [&](std::complex<double> z) { return s.streamFunction(z + shift); };
    addContours(p.items, p.world, psi, inside, 240, int(240 / aspect), 24,
                over(palette::kInk, 0.55f, toColor(view_.background)), 1.1f * pt_);
  }
}

void VortexView::drawTrails(Panel& p, const VortexHistory& h, size_t last) const {
  // thin, faint paths of every vortex over samples [0, last), from the sample it first appears
  // in, coloured by the sign of its κ there
  std::vector<size_t> born;  // per vortex: the first sample holding it
  for (size_t i = 0; i < last; ++i)
    while (born.size() < static_cast<size_t>(h[i].state.size())) born.push_back(i);
  const std::vector<Vec2> body = body_frame_ ? bodyPath(h, last) : std::vector<Vec2>{};
  for (size_t k = 0; k < born.size(); ++k) {
    Polyline l;
    for (size_t i = born[k]; i < last; ++i) {
      const sim::VortexState& s = h[i].state;
      if (static_cast<int>(k) < s.size()) l.points.push_back({float(s.x()[k]), float(s.y()[k])});
    }
    if (l.points.size() < 2) continue;
    if (body_frame_) {
      const size_t offset = body.size() - l.points.size();
      for (size_t i = 0; i < l.points.size(); ++i) {
        l.points[i].x -= body[offset + i].x;
        l.points[i].y -= body[offset + i].y;
      }
    }
    const bool positive = h[born[k]].state.kappa()[k] >= 0;
    l.color = over(positive ? palette::kPositive : palette::kNegative, 0.45f,
                   toColor(view_.background));
    l.width_px = 1.2f * pt_;
    p.items.emplace_back(std::move(l));
  }
}

void VortexView::drawVortices(Panel& p, const sim::VortexState& s) const {
  // disc area grows with |κ|, relative to the strongest vortex present
  double kmax = 0;
  for (double k : s.kappa()) kmax = std::max(kmax, std::abs(k));
  for (int k = 0; k < s.size(); ++k) {
    const double kap = s.kappa()[k];
    Disc d;
    d.center = toView(s.x()[k], s.y()[k], s);
    d.radius = float((4.5 + 6.0 * std::sqrt(std::abs(kap) / (kmax > 0 ? kmax : 1))) * pt_);
    d.radius_px = true;
    d.fill = kap >= 0 ? palette::kPositive : palette::kNegative;
    d.outline = Color{1, 1, 1, 0.9f};
    d.outline_px = 1.0f * pt_;
    p.items.emplace_back(d);
  }
}

void VortexView::drawBody(Panel& p, const sim::VortexState& s) const {
  const Vec2 c = toView(s.centre().real(), s.centre().imag(), s);
  Disc body;
  body.center = c;
  body.radius = float(s.radius());
  body.fill = Color{0.88f, 0.88f, 0.90f, 1};
  body.outline = palette::kInk;
  body.outline_px = 2.0f * pt_;
  p.items.emplace_back(body);
  // heading mark: a radius at θ_c
  const Pose2 pose{c.x, c.y, s.heading()};
  Polyline mark;
  mark.points = {pose.apply(0, 0), pose.apply(0.85 * s.radius(), 0)};
  mark.color = palette::kInk;
  mark.width_px = 2.2f * pt_;
  p.items.emplace_back(std::move(mark));
}

void VortexView::drawPath(Panel& p, const VortexHistory& h, size_t last,
                          const sim::VortexState& s) const {
  // the body's path over samples [0, last), a white ringed dot where it started, an ink dot where it
  // is now (no agent hue)
  const std::vector<Vec2> body_path = bodyPath(h, last);
  if (body_path.size() >= 2 && !body_frame_) {
    Polyline l;
    l.points = body_path;
    l.color = palette::kInk;
    l.width_px = 2.0f * pt_;
    p.items.emplace_back(std::move(l));
  }
  if (body_path.empty()) return;
  Disc start, now;
  start.center = toView(body_path.front().x, body_path.front().y, s);
  now.center = toView(s.centre().real(), s.centre().imag(), s);
  start.radius = now.radius = 4.5f * pt_;
  start.radius_px = now.radius_px = true;
  start.fill = palette::kStart;
  start.outline = palette::kEnd;
  start.outline_px = 1.8f * pt_;
  now.fill = palette::kEnd;
  now.outline = palette::kStart;
  now.outline_px = 1.2f * pt_;
  p.items.emplace_back(start);
  p.items.emplace_back(now);
}

void VortexView::drawTarget(Panel& p, const sim::VortexState& s) const {
  // a PD controller's set-point as a cross
  const sim::EjectionSpec& e = ejection_;
  if (e.controller != sim::EjectionController::Pd && e.controller != sim::EjectionController::VectorPd) return;
  const Vec2 c = toView(e.target_x, e.target_y, s);
  const float h = float(0.3 * s.radius());
  for (const auto& [dx, dy] : {std::pair{h, h}, std::pair{h, -h}}) {
    Polyline l;
    l.points = {{c.x - dx, c.y - dy}, {c.x + dx, c.y + dy}};
    l.color = palette::kInk;
    l.width_px = 3.0f * pt_;
    p.items.emplace_back(std::move(l));
  }
}

void VortexView::drawPanel(Panel& p, const VortexHistory& h, double t) const {
  const sim::VortexState& s = h.at(t)->state;
  const size_t last = h.countUpTo(t);
  if (layer("flow")) drawFlow(p, s);
  if (layer("trails")) drawTrails(p, h, last);
  if (layer("body")) drawBody(p, s);
  if (layer("path")) drawPath(p, h, last, s);
  if (layer("vortices")) drawVortices(p, s);
  if (layer("path")) drawTarget(p, s);  // on top: the set-point may lie under the body
}

Frame VortexView::build(const VortexHistory& history, double t) const {
  const sim::VortexState& s = history.at(t)->state;
  Frame f;
  f.width = width_;
  f.height = height_;
  f.background = toColor(view_.background);
  Panel p;
  p.viewport = {0, 0, float(width_), float(height_)};
  p.world = camera(t, s, double(width_) / height_);
  drawPanel(p, history, t);
  f.panels.push_back(std::move(p));
  if (layer("colorbar") && layer("flow") && speed_range_.first > 0) {
    const float h = 0.45f * height_, w = 14 * pt_;
    addColorBar(f, {width_ - 90 * pt_, 0.5f * (height_ - h), w, h}, speed_range_.first,
                speed_range_.second, "|u|", 15 * pt_);
  }
  if (view_.overlay && layer("overlay")) {
    Overlay& o = f.overlay;
    o.visible = true;
    o.title = title_.empty() ? "ambient" : title_;
    o.font_px = overlayFontPx(height_, pt_);
    const sim::VortexDiagnostics d = s.diagnostics();
    o.lines.push_back("t = " + fixed(t, 2) + " s");
    o.lines.push_back("vortices: " + std::to_string(s.size()));
    o.lines.push_back("U = (" + fixed(d.u, 4) + ", " + fixed(d.v, 4) + ")");
  }
  return f;
}

}  // namespace ambient::viz
