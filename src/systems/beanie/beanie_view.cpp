// Beanies on a platform: plate, trails, ghosts, bodies, overlay.
#include "systems/beanie/beanie_view.h"

#include <algorithm>
#include <cmath>

#include "viz/shapes.h"
#include "viz/style.h"

namespace ambient::viz {

BeanieSample sampleBeanies(const sim::BeanieSystem& system, double t, const Eigen::VectorXd& y) {
  BeanieSample s;
  s.t = t;
  s.platform = system.platformPosition(y);
  for (int i = 0; i < system.beanieCount(); ++i) s.beanies.push_back(system.beanie(y, i));
  s.diag = system.diagnostics(t, y);
  return s;
}

void BeanieExtents::add(const BeanieSample& s) {
  BeaniePlaces at{s.t, s.platform, {}};
  for (const sim::BeaniePose& b : s.beanies) {
    world.add(b.x + s.platform.x(), b.y + s.platform.y());
    relative.add(b.x, b.y);
    at.beanies.emplace_back(b.x, b.y);
  }
  places.push_back(std::move(at));
}

BeanieView::BeanieView(const scene::ViewSpec& view, const sim::BeanieSystemSpec& model,
                       std::string title, double scale, int width, int height)
    : view_(view), title_(std::move(title)), width_(width), height_(height),
      platform_frame_(view.frame == "platform"),
      platform_moves_(model.platform.drive == sim::PlatformDrive::Free ||
                      model.platform.drive == sim::PlatformDrive::Tethered) {
  pt_ = scaleFor(height, scale).px_per_pt;
  // the largest wheel distance sets the size of every body (a = 0 still draws a body)
  body_ = 0;
  for (const sim::BeanieParams& b : model.beanies) {
    body_ = std::max(body_, b.a);
    wheel_a_.push_back(b.a);
  }
  if (body_ <= 0) body_ = 1;
}

bool BeanieView::layer(const std::string& l) const {
  // by default every layer, ghosts when there are any
  if (!view_.layers.listed) return l != "ghosts" || view_.ghosts > 0;
  return view_.layers.has(l);
}

Color BeanieView::ground() const {
  return toColor(layer("platform") ? view_.platform : view_.background);
}

void BeanieView::setExtents(const BeanieExtents& extents) {
  // the track takes the places it has not seen (a viewer's run grows); a run that is not the
  // one tracked starts it anew
  const bool same_run = tracked_ <= extents.places.size() &&
                        (tracked_ == 0 || extents.places[tracked_ - 1].t == extents_.places[tracked_ - 1].t);
  if (!same_run) {
    track_.clear();
    tracked_ = 0;
  }
  extents_ = extents;
  for (; tracked_ < extents_.places.size(); ++tracked_)
    track_.add(extents_.places[tracked_].t, subject(extents_.places[tracked_]));
  track_.solve(view_.camera.smoothing_sim);
}

Eigen::Vector2d BeanieView::platformOffset(const Eigen::Vector2d& platform) const {
  return platform_frame_ ? Eigen::Vector2d(0, 0) : platform;
}

Eigen::Vector2d BeanieView::toView(const BeanieSample& s, int i) const {
  const sim::BeaniePose& b = s.beanies[i];
  return Eigen::Vector2d(b.x, b.y) + platformOffset(s.platform);
}

Extent BeanieView::subject(const BeaniePlaces& s) const {
  // the followed beanies' centres, padded by a body on every side, and a free platform's origin
  // (the whole plate when the platform itself is followed and has a size)
  const scene::FollowSpec& f = view_.camera.follow;
  const Eigen::Vector2d o = platformOffset(s.platform);
  const double pad = 1.5 * body_;
  Extent e;
  const bool all = f.target == "all";
  if (all || f.target == "beanies")
    for (const Eigen::Vector2d& b : s.beanies) e.add(b.x() + o.x(), b.y() + o.y(), pad);
  if (f.target == "beanie" && f.index < static_cast<int>(s.beanies.size()))
    e.add(s.beanies[f.index].x() + o.x(), s.beanies[f.index].y() + o.y(), pad);
  if (f.target == "centroid" && !s.beanies.empty()) {
    Eigen::Vector2d c(0, 0);
    for (const Eigen::Vector2d& b : s.beanies) c += b;
    c /= static_cast<double>(s.beanies.size());
    e.add(c.x() + o.x(), c.y() + o.y(), pad);
  }
  // a pushed platform's origin while it is near the beanies (within 2.5 × their size, at
  // least 3 bodies): farther off it would shrink them to dots, and the grid shows its motion
  if (all && platform_moves_ && e.valid()) {
    const double size = std::max(std::hypot(e.width(), e.height()) / 2, 3 * body_);
    const double dx = o.x() - 0.5 * (e.xmin + e.xmax), dy = o.y() - 0.5 * (e.ymin + e.ymax);
    if (std::hypot(dx, dy) <= 2.5 * size) e.add(o.x(), o.y(), pad);
  }
  if (f.target == "platform") e.add(o.x(), o.y(), pad);
  if (f.target == "platform" && view_.plate_w > 0) {
    e.add(o.x() - 0.5 * view_.plate_w, o.y() - 0.5 * view_.plate_h);
    e.add(o.x() + 0.5 * view_.plate_w, o.y() + 0.5 * view_.plate_h);
  }
  return e;
}

WorldRect BeanieView::camera(double t, const BeanieSample& s) const {
  const double aspect = static_cast<double>(width_) / height_;
  const scene::CameraSpec& v = view_.camera;
  const double least = v.span > 0 ? v.span : 6 * body_;
  if (v.mode == scene::CameraMode::Fixed) return centredRect(v.center_x, v.center_y, least, aspect);
  if (v.mode == scene::CameraMode::Fit) {
    Extent e = platform_frame_ ? extents_.relative : extents_.world;
    if (!e.valid()) e.add(toView(s, 0).x(), toView(s, 0).y());
    e.add(Extent{e.xmin - 1.5 * body_, e.xmax + 1.5 * body_, e.ymin - 1.5 * body_, e.ymax + 1.5 * body_});
    return fitRect(e, aspect, 0.04, least);
  }
  // group and follow: from the smoothed track of the run, or from this sample alone when there
  // was no pre-pass
  CameraTrack alone;
  const CameraTrack* track = &track_;
  if (track_.empty()) {
    BeaniePlaces at{s.t, s.platform, {}};
    for (const sim::BeaniePose& b : s.beanies) at.beanies.emplace_back(b.x, b.y);
    alone.add(s.t, subject(at));
    alone.solve(0);
    track = &alone;
  }
  // a lone beanie (a box of 3 bodies) fills most of a view 4.5 bodies high
  constexpr double kMargin = 0.1;  // of the subject's size, on every side
  if (v.mode == scene::CameraMode::Group) return track->rect(t, aspect, kMargin, v.span > 0 ? v.span : 4.5 * body_);
  // follow: centred, at the zoom the subject needs at its largest
  const Vec2 c = track->centre(t);
  const double span = v.span > 0 ? v.span : std::max(least, track->largestSpan(aspect, kMargin));
  return centredRect(c.x, c.y, span, aspect);
}

namespace {
// `r` with a margin on every side
WorldRect grown(const WorldRect& r, double margin) {
  return {r.xmin - margin, r.xmax + margin, r.ymin - margin, r.ymax + margin};
}

// the overlap of two rectangles (empty, min > max, if they do not meet)
WorldRect intersect(const WorldRect& a, const WorldRect& b) {
  return {std::max(a.xmin, b.xmin), std::min(a.xmax, b.xmax), std::max(a.ymin, b.ymin),
          std::min(a.ymax, b.ymax)};
}

// whether `outer` contains `inner` with room to spare for the anti-aliased edge
bool covers(const WorldRect& outer, const WorldRect& inner) {
  const double pad = 0.01 * std::max(inner.xmax - inner.xmin, inner.ymax - inner.ymin);
  return outer.xmin <= inner.xmin - pad && outer.xmax >= inner.xmax + pad &&
         outer.ymin <= inner.ymin - pad && outer.ymax >= inner.ymax + pad;
}
}  // namespace

void BeanieView::drawPlatform(Panel& p, const BeanieSample& s) const {
  // the plate moves with x_p: a rectangle of [platform] size centred on its origin, or without
  // a size an unbounded plate under the whole view; its grid shows the recoil
  const Eigen::Vector2d o = platformOffset(s.platform);
  const bool bounded = view_.plate_w > 0 && view_.plate_h > 0;
  const WorldRect plate = bounded ? WorldRect{o.x() - 0.5 * view_.plate_w, o.x() + 0.5 * view_.plate_w,
                                              o.y() - 0.5 * view_.plate_h, o.y() + 0.5 * view_.plate_h}
                                  : grown(p.world, 0.05 * (p.world.ymax - p.world.ymin));
  const Color fill = toColor(view_.platform);
  Polygon rect;
  rect.points = {{float(plate.xmin), float(plate.ymin)}, {float(plate.xmax), float(plate.ymin)},
                 {float(plate.xmax), float(plate.ymax)}, {float(plate.xmin), float(plate.ymax)}};
  rect.fill = fill;
  // a plate that covers the whole view is the view's background: the renderer clears to it
  // instead of shading every pixel of a polygon (the same pixels, a fraction of the work)
  if (covers(plate, p.world)) {
    p.background = fill;
  } else {
    p.items.emplace_back(rect);
  }
  // a grid fixed to the plate. Only the part in view is drawn, and no minor line under a major
  // one (long thin lines are most of llvmpipe's work)
  const double span = p.world.ymax - p.world.ymin;
  const double step = niceStep(span, 10);
  const WorldRect seen = intersect(plate, grown(p.world, 0.02 * span));
  addGrid(p.items, seen, step, o.x(), o.y(), mix(fill, palette::kInk, 0.12f), 1.0f * pt_, 5);
  addGrid(p.items, seen, step * 5, o.x(), o.y(), mix(fill, palette::kInk, 0.25f), 1.6f * pt_);
  if (!bounded) return;
  Polyline border;
  border.points = rect.points;
  border.closed = true;
  border.color = mix(fill, palette::kInk, 0.45f);
  border.width_px = 2.0f * pt_;
  p.items.emplace_back(std::move(border));
}

void BeanieView::drawPlatformMark(Panel& p, const BeanieSample& s) const {
  // the platform's origin (the point x_p, where its centre of mass starts relative to the
  // beanies) as a ringed cross, so that how far it recoils shows against the beanies
  const Eigen::Vector2d o = platformOffset(s.platform);
  const Color ink = mix(toColor(view_.platform), palette::kInk, 0.7f);
  Disc ring;
  ring.center = {float(o.x()), float(o.y())};
  ring.radius = 7.0f * pt_;
  ring.radius_px = true;
  ring.fill = toColor(view_.platform);
  ring.outline = ink;
  ring.outline_px = 1.8f * pt_;
  p.items.emplace_back(ring);
  const double px_per_unit = p.viewport.h / (p.world.ymax - p.world.ymin);
  const double h = 11.0 * pt_ / px_per_unit;
  for (const auto& [dx, dy] : {std::pair{h, 0.0}, std::pair{0.0, h}}) {
    Polyline l;
    l.points = {{float(o.x() - dx), float(o.y() - dy)}, {float(o.x() + dx), float(o.y() + dy)}};
    l.color = ink;
    l.width_px = 1.8f * pt_;
    p.items.emplace_back(std::move(l));
  }
}

void BeanieView::drawTrails(Panel& p, const BeanieHistory& h, double t) const {
  // the samples up to t in the view frame; whole-run trails are solid, a finite trail fades out
  // towards its tail
  const double window = view_.trail;
  const size_t last = h.countUpTo(t);
  const size_t first = window > 0 ? h.firstFrom(t - window) : 0;
  if (last < first + 2) return;
  if (platform_moves_ && !platform_frame_) {
    // the platform origin's path, thin and grey: its recoil
    Polyline l;
    for (size_t k = first; k < last; ++k) l.points.push_back({float(h[k].platform.x()), float(h[k].platform.y())});
    l.color = mix(ground(), palette::kInk, 0.45f);
    l.width_px = 1.4f * pt_;
    p.items.emplace_back(std::move(l));
  }
  for (size_t i = 0; i < wheel_a_.size(); ++i) {
    Polyline l;
    l.points.reserve(last - first);
    for (size_t k = first; k < last; ++k) {
      const Eigen::Vector2d c = toView(h[k], static_cast<int>(i));
      l.points.push_back({float(c.x()), float(c.y())});
    }
    l.color = agentColor(view_, static_cast<int>(i));
    l.width_px = 2.5f * pt_;
    if (window > 0) {
      const size_t n = l.points.size();
      for (size_t k = 0; k < n; ++k)
        l.colors.push_back(over(l.color, 0.1f + 0.9f * float(k) / float(n - 1), ground()));
    }
    p.items.emplace_back(std::move(l));
  }
}

void BeanieView::drawGhosts(Panel& p, const BeanieHistory& h, double t) const {
  // a ghost every ghost_interval seconds from the first sample on; the last `ghosts` before t,
  // fainter the older they are
  if (view_.ghosts <= 0) return;
  std::vector<const BeanieSample*> ghosts;
  const size_t last = h.countUpTo(t);
  for (size_t k = 0; k < last; ++k)
    if (ghosts.empty() || h[k].t >= ghosts.back()->t + view_.ghost_interval - 1e-9) ghosts.push_back(&h[k]);
  const int n = std::min<int>(view_.ghosts, static_cast<int>(ghosts.size()));
  for (int g = 0; g < n; ++g) {
    const BeanieSample& gh = *ghosts[ghosts.size() - n + g];
    if (gh.t >= t) continue;
    const float alpha = 0.12f + 0.25f * float(g + 1) / float(n);
    const Eigen::Vector2d o = platformOffset(gh.platform);
    for (size_t i = 0; i < gh.beanies.size(); ++i)
      drawBeanie(p, static_cast<int>(i), gh.beanies[i].x + o.x(), gh.beanies[i].y + o.y(),
                 gh.beanies[i], alpha);
  }
}

void BeanieView::drawBeanie(Panel& p, int i, double x, double y, const sim::BeaniePose& b,
                            float alpha) const {
  // when the camera is far out, draw the body as a glyph at least ~30 pt long (scaled about its
  // centre of mass, wheel included) so it stays visible; close up it is to scale
  const double px_per_unit = p.viewport.h / (p.world.ymax - p.world.ymin);
  const double glyph = std::max(1.0, 30.0 * pt_ / (2.2 * body_ * px_per_unit));
  const double L = body_ * glyph;
  const Pose2 pose{x, y, b.theta};
  const Color c = agentColor(view_, i);
  const double a = wheel_a_[i] * glyph;
  // body: an egg from behind the wheel to the nose, tinted with the agent colour
  Polygon body;
  body.points = place(pose, eggOutline(1.35 * L, 0.85 * L, 0.62 * L, 72));
  body.fill = withAlpha(mix(c, Color{1, 1, 1, 1}, 0.72f), alpha);
  Polyline outline;
  outline.points = body.points;
  outline.closed = true;
  outline.color = over(c, alpha, ground());
  outline.width_px = 2.2f * pt_;
  p.items.emplace_back(std::move(body));
  p.items.emplace_back(std::move(outline));
  // the wheel: a knife edge along the heading, a behind the centre of mass
  Polygon wheel;
  wheel.points = place(Pose2{pose.apply(-a, 0).x, pose.apply(-a, 0).y, b.theta},
                       rectOutline(0.55 * L, 0.13 * L));
  wheel.fill = withAlpha(palette::kInk, alpha);
  p.items.emplace_back(std::move(wheel));
  // the rotor on top of the centre of mass, with a mark at its absolute angle θ + φ
  Disc rotor;
  rotor.center = {float(x), float(y)};
  rotor.radius = float(0.36 * L);
  rotor.fill = withAlpha(Color{1, 1, 1, 1}, alpha);
  rotor.outline = withAlpha(mix(c, palette::kInk, 0.35f), alpha);
  rotor.outline_px = 2.0f * pt_;
  p.items.emplace_back(rotor);
  const Pose2 rp{x, y, b.theta + b.phi};
  Polyline mark;
  mark.points = {rp.apply(0, 0), rp.apply(0.33 * L, 0)};
  mark.color = over(palette::kInk, alpha, ground());
  mark.width_px = 2.4f * pt_;
  p.items.emplace_back(std::move(mark));
  Disc com;
  com.center = {float(x), float(y)};
  com.radius = 2.6f * pt_;
  com.radius_px = true;
  com.fill = withAlpha(palette::kInk, alpha);
  p.items.emplace_back(com);
}

void BeanieView::fillOverlay(Frame& f, const BeanieSample& s) const {
  // title, time, and the nonholonomic momenta of the first few beanies
  Overlay& o = f.overlay;
  o.visible = true;
  o.title = title_.empty() ? "ambient" : title_;
  o.font_px = overlayFontPx(height_, pt_);
  o.lines.push_back("t = " + fixed(s.t, 2) + " s");
  const size_t n = std::min<size_t>(s.beanies.size(), 4);
  for (size_t i = 0; i < n; ++i) {
    // a [[beanie]] label names its line ("lead: J_LT = ..."), else the beanie's number does
    const std::string label = i < view_.labels.size() ? view_.labels[i] : "";
    const std::string k = !label.empty() || s.beanies.size() == 1 ? "" : std::to_string(i + 1);
    o.lines.push_back((label.empty() ? "" : label + ": ") + "J_LT" + k + " = " +
                      fixed(s.diag.J_LT[i], 4) + "   J_RW" + k + " = " + fixed(s.diag.J_RW[i], 4));
  }
}

Frame BeanieView::build(const BeanieHistory& h, double t) const {
  const BeanieSample& s = *h.at(t);
  Frame f;
  f.width = width_;
  f.height = height_;
  f.background = toColor(view_.background);
  Panel p;
  p.viewport = {0, 0, float(width_), float(height_)};
  p.world = camera(t, s);
  if (layer("platform")) drawPlatform(p, s);
  if (layer("trail")) drawTrails(p, h, t);
  if (layer("platform") && platform_moves_) drawPlatformMark(p, s);
  if (layer("ghosts")) drawGhosts(p, h, t);
  if (layer("beanie")) {
    for (size_t i = 0; i < s.beanies.size(); ++i) {
      const Eigen::Vector2d c = toView(s, static_cast<int>(i));
      drawBeanie(p, static_cast<int>(i), c.x(), c.y(), s.beanies[i], 1.0f);
    }
  }
  f.panels.push_back(std::move(p));
  if (view_.overlay && layer("overlay")) fillOverlay(f, s);
  return f;
}

}  // namespace ambient::viz
