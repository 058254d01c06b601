// Frame -> instance arrays + commands. All geometry is converted to GL pixels here, so the
// shaders only map pixels to clip space.
#include "render/frame_batch.h"

#include <algorithm>
#include <cmath>

#include "viz/simplify.h"
#include "render/triangulate.h"

namespace ambient::render {
namespace {

void pushColor(std::vector<float>& v, const viz::Color& c) {
  v.insert(v.end(), {c.r, c.g, c.b, c.a});
}

// a pixel rectangle (top-left origin) as a GL scissor box, rounded to whole pixels
void toScissor(const viz::PixelRect& r, int image_height, int out[4]) {
  const long x0 = std::lround(r.x), x1 = std::lround(r.x + r.w);
  const long y0 = std::lround(r.y), y1 = std::lround(r.y + r.h);
  out[0] = static_cast<int>(x0);
  out[1] = static_cast<int>(image_height - y1);
  out[2] = static_cast<int>(std::max(0L, x1 - x0));
  out[3] = static_cast<int>(std::max(0L, y1 - y0));
}

// whether the panel's opaque background covers the whole width x height frame
bool coversFrame(const viz::Panel& panel, int width, int height) {
  if (panel.background.a < 1) return false;
  int box[4];
  toScissor(panel.viewport, height, box);
  return box[0] <= 0 && box[1] <= 0 && box[0] + box[2] >= width && box[1] + box[3] >= height;
}

// whether two point lists are the same points, exactly
bool samePoints(const std::vector<viz::Vec2>& a, const std::vector<viz::Vec2>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                    [](const viz::Vec2& p, const viz::Vec2& q) { return p.x == q.x && p.y == q.y; });
}

// whether `next` (the item after `poly`) hides the polygon's feather
bool outlineHidesFeather(const viz::Polygon& poly, const viz::Item* next) {
  // the feather reaches 0.5 px outside the boundary; an opaque solid outline along the same
  // points covers 1 px less than its width fully (half width - 0.5 px each side), and a pixel
  // it covers fully is its colour whatever lay below. 2.1 px leaves 0.05 px of room for
  // rounding in the coverage.
  const auto* line = next ? std::get_if<viz::Polyline>(next) : nullptr;
  if (!line || !line->closed || line->dash_px > 0 || line->width_px < 2.1f) return false;
  if (!samePoints(line->points, poly.points)) return false;
  if (line->colors.size() == line->points.size())
    return std::all_of(line->colors.begin(), line->colors.end(),
                       [](const viz::Color& c) { return c.a >= 1; });
  return line->color.a >= 1;
}

}  // namespace

PanelMap::PanelMap(const viz::Panel& panel, int height) : image_height(height) {
  const viz::PixelRect& v = panel.viewport;
  const viz::WorldRect& w = panel.world;
  sx = v.w / (w.xmax - w.xmin);
  sy = v.h / (w.ymax - w.ymin);
  ox = v.x - w.xmin * sx;
  oy = (height - v.y - v.h) - w.ymin * sy;
}

viz::Vec2 PanelMap::gl(viz::Vec2 w) const {
  return {static_cast<float>(w.x * sx + ox), static_cast<float>(w.y * sy + oy)};
}

viz::Vec2 PanelMap::topLeft(viz::Vec2 w) const {
  viz::Vec2 p = gl(w);
  return {p.x, static_cast<float>(image_height) - p.y};
}

void FrameBatch::build(const viz::Frame& frame) {
  capsules.clear();
  discs.clear();
  arrows.clear();
  fills.clear();
  rasters.clear();
  commands.clear();
  texts.clear();
  axis_lines.clear();
  height_ = frame.height;  // stencil_ref_ carries over: see nextStencilRef

  // an opaque first panel over the whole frame is the clear colour: a clear costs llvmpipe
  // almost nothing, shading every pixel of a full-frame polygon costs milliseconds
  clear_color = frame.background;
  const viz::Panel* cleared = nullptr;
  if (!frame.panels.empty() && coversFrame(frame.panels.front(), frame.width, frame.height)) {
    cleared = &frame.panels.front();
    clear_color = cleared->background;
  }

  // items in order, panel by panel; text is collected for the pass after all geometry
  for (const viz::Panel& panel : frame.panels) {
    const PanelMap map(panel, frame.height);
    if (&panel != cleared) addPanelBackground(panel);
    if (panel.clip) toScissor(panel.viewport, frame.height, scissor_);
    else scissor_[2] = scissor_[3] = -1;
    // strokes the CPU can draw before any GL command: the first items over the clear colour
    bool leading = cpu_axis_lines && &panel == cleared;
    for (size_t k = 0; k < panel.items.size(); ++k) {
      const viz::Item& item = panel.items[k];
      const auto* p = std::get_if<viz::Polyline>(&item);
      leading = leading && p && addAxisLines(*p, map);
      if (leading) continue;
      const viz::Item* next = k + 1 < panel.items.size() ? &panel.items[k + 1] : nullptr;
      if (p) addPolyline(*p, map);
      else if (auto* g = std::get_if<viz::Polygon>(&item))
        addPolygon(*g, map, !outlineHidesFeather(*g, next));
      else if (auto* d = std::get_if<viz::Disc>(&item)) addDisc(*d, map);
      else if (auto* a = std::get_if<viz::ArrowField>(&item)) addArrows(*a, map);
      else if (auto* r = std::get_if<viz::Raster>(&item)) addRaster(*r, map);
      else if (auto* t = std::get_if<viz::Text>(&item))
        texts.push_back({t, t->pos_px ? t->pos : map.topLeft(t->pos)});
    }
  }
}

void FrameBatch::push(Pass pass, int first, int count, gl::Stencil stencil, int ref) {
  if (count <= 0 && pass != Pass::kClearStencil) return;
  // extend the previous command when nothing but the range would change
  if (!commands.empty() && stencil == gl::Stencil::kOff && pass != Pass::kRaster) {
    Command& last = commands.back();
    if (last.pass == pass && last.stencil == gl::Stencil::kOff &&
        last.first + last.count == first && std::equal(scissor_, scissor_ + 4, last.scissor)) {
      last.count += count;
      return;
    }
  }
  Command c{pass, first, count, stencil, ref};
  std::copy(scissor_, scissor_ + 4, c.scissor);
  commands.push_back(c);
}

int FrameBatch::nextStencilRef() {
  // every mark gets a reference no pixel holds yet, so the buffer needs no clear per frame
  // (a full-frame stencil clear costs llvmpipe about a millisecond at 1080p): references
  // keep counting across frames, and after 255 of them the buffer is cleared and they start
  // over. The first frame starts at 255, so its first mark clears whatever the buffer held.
  if (stencil_ref_ == 255) {
    commands.push_back(Command{Pass::kClearStencil});
    stencil_ref_ = 0;
  }
  return ++stencil_ref_;
}

void FrameBatch::addPanelBackground(const viz::Panel& panel) {
  if (panel.background.a <= 0) return;
  // two triangles over the pixel rectangle, always clipped to it
  toScissor(panel.viewport, height_, scissor_);
  const float x0 = static_cast<float>(scissor_[0]), y0 = static_cast<float>(scissor_[1]);
  const float x1 = x0 + scissor_[2], y1 = y0 + scissor_[3];
  const int first = static_cast<int>(fills.size()) / kFillFloats;
  for (auto [x, y] : {std::pair{x0, y0}, {x1, y0}, {x1, y1}, {x0, y0}, {x1, y1}, {x0, y1}}) {
    fills.insert(fills.end(), {x, y});
    pushColor(fills, panel.background);
  }
  push(Pass::kFill, first, 6);
}

void FrameBatch::pushCapsule(viz::Vec2 a, viz::Vec2 b, const viz::Color& ca,
                             const viz::Color& cb, float arc, float half_width, float dash) {
  capsules.insert(capsules.end(), {a.x, a.y, b.x, b.y});
  pushColor(capsules, ca);
  pushColor(capsules, cb);
  capsules.insert(capsules.end(), {arc, half_width, dash, 0.0f});
}

void FrameBatch::addPolyline(const viz::Polyline& line, const PanelMap& map) {
  const size_t n = line.points.size();
  if (n == 0) return;
  const bool per_vertex = line.colors.size() == n;
  auto color = [&](size_t i) -> const viz::Color& { return per_vertex ? line.colors[i] : line.color; };

  // translucent strokes mark the stencil so overlapping capsules blend once
  bool translucent = line.color.a < 1;
  if (per_vertex)
    translucent = std::any_of(line.colors.begin(), line.colors.end(),
                              [](const viz::Color& c) { return c.a < 1; });

  // the points in px; an open one-colour solid line keeps only the points that show (within
  // 0.01 px, a twentieth of a level of coverage at most): a 1200-point trail becomes ~200
  scratch_.clear();
  for (const viz::Vec2& p : line.points) scratch_.push_back(map.gl(p));
  kept_.clear();
  if (n > 2 && !line.closed && !per_vertex && line.dash_px <= 0) {
    viz::keepVisiblePoints(scratch_, 0.01f, kept_);
  } else {
    for (size_t i = 0; i < n; ++i) kept_.push_back(static_cast<int>(i));
  }

  // one capsule per segment (a single point is a dot); arc length in px drives dashes
  const int first = static_cast<int>(capsules.size()) / kCapsuleFloats;
  const size_t m = kept_.size();
  const size_t segments = m == 1 ? 1 : (line.closed && m > 2 ? m : m - 1);
  const float half = 0.5f * line.width_px;
  float arc = 0;
  for (size_t i = 0; i < segments; ++i) {
    const size_t ia = kept_[i], ib = kept_[m == 1 ? 0 : (i + 1) % m];
    const viz::Vec2 a = scratch_[ia], b = scratch_[ib];
    pushCapsule(a, b, color(ia), color(ib), arc, half, line.dash_px);
    arc += std::hypot(b.x - a.x, b.y - a.y);
  }
  if (translucent) push(Pass::kCapsule, first, static_cast<int>(segments), gl::Stencil::kOnce,
                        nextStencilRef());
  else push(Pass::kCapsule, first, static_cast<int>(segments));
}

bool FrameBatch::addAxisLines(const viz::Polyline& line, const PanelMap& map) {
  // only what AxisLineRaster reproduces exactly: one opaque colour, solid, every segment
  // along x or y in pixels (the panel mapping neither rotates nor shears, so world-aligned
  // segments stay aligned)
  const size_t n = line.points.size();
  if (n < 2 || line.dash_px > 0 || line.width_px <= 0) return false;
  // per-vertex colours count only when there is one per point, as in addPolyline
  const bool per_vertex = line.colors.size() == n;
  const viz::Color c = per_vertex ? line.colors.front() : line.color;
  auto same = [&](const viz::Color& o) { return o.r == c.r && o.g == c.g && o.b == c.b && o.a == c.a; };
  if (c.a < 1 || (per_vertex && !std::all_of(line.colors.begin(), line.colors.end(), same)))
    return false;
  const size_t segments = line.closed && n > 2 ? n : n - 1;
  scratch_.clear();
  for (const viz::Vec2& p : line.points) scratch_.push_back(map.gl(p));
  auto finite = [](viz::Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); };
  for (size_t i = 0; i < segments; ++i) {
    const viz::Vec2 a = scratch_[i], b = scratch_[(i + 1) % n];
    if ((a.x != b.x && a.y != b.y) || !finite(a) || !finite(b)) return false;
  }

  // one AxisLine a segment, as the GL path draws one capsule a segment
  for (size_t i = 0; i < segments; ++i) {
    AxisLine l{scratch_[i], scratch_[(i + 1) % n], 0.5f * line.width_px, c, {}};
    std::copy(scissor_, scissor_ + 4, l.scissor);
    axis_lines.push_back(l);
  }
  return true;
}

void FrameBatch::addPolygon(const viz::Polygon& poly, const PanelMap& map, bool feather) {
  scratch_.clear();
  for (const viz::Vec2& p : poly.points) scratch_.push_back(map.gl(p));
  const std::vector<int> tris = triangulate(scratch_);
  if (tris.empty()) return;

  // the fill marks its pixels; the 1 px feather (zero-width capsules on the boundary) then
  // only touches pixels outside it, so the edge is anti-aliased without seams or overlap
  const int ref = nextStencilRef();
  const int first = static_cast<int>(fills.size()) / kFillFloats;
  for (int i : tris) {
    fills.insert(fills.end(), {scratch_[i].x, scratch_[i].y});
    pushColor(fills, poly.fill);
  }
  push(Pass::kFill, first, static_cast<int>(tris.size()), gl::Stencil::kWrite, ref);
  if (!feather) return;

  const int edges_first = static_cast<int>(capsules.size()) / kCapsuleFloats;
  const size_t n = scratch_.size();
  for (size_t i = 0; i < n; ++i)
    pushCapsule(scratch_[i], scratch_[(i + 1) % n], poly.fill, poly.fill, 0, 0, 0);
  push(Pass::kCapsule, edges_first, static_cast<int>(n), gl::Stencil::kOnce, ref);
}

void FrameBatch::addDisc(const viz::Disc& disc, const PanelMap& map) {
  // world radii scale by the mean of the axis scales (the mapping may stretch)
  const float r = disc.radius_px ? disc.radius
                                 : static_cast<float>(disc.radius * std::sqrt(std::abs(map.sx * map.sy)));
  const viz::Vec2 c = map.gl(disc.center);
  const int first = static_cast<int>(discs.size()) / kDiscFloats;
  discs.insert(discs.end(), {c.x, c.y, r, disc.outline_px});
  pushColor(discs, disc.fill);
  pushColor(discs, disc.outline);
  push(Pass::kDisc, first, 1);
}

void FrameBatch::addArrows(const viz::ArrowField& field, const PanelMap& map) {
  const int first = static_cast<int>(arrows.size()) / kArrowFloats;
  int count = 0;
  for (const viz::Arrow& arrow : field.arrows) {
    // direction and length in pixels; the head takes at most 60 % of a short arrow
    const double dx = arrow.dir.x * map.sx, dy = arrow.dir.y * map.sy;
    const double norm = std::hypot(dx, dy);
    if (norm <= 0) continue;
    const float len = static_cast<float>(field.length * norm);
    const float head = std::min(field.head_px, 0.6f * len);
    const viz::Vec2 b = map.gl(arrow.base);
    arrows.insert(arrows.end(), {b.x, b.y, static_cast<float>(dx / norm), static_cast<float>(dy / norm),
                                 len, 0.5f * field.shaft_px, head, 0.4f * head});
    pushColor(arrows, arrow.color);
    ++count;
  }
  push(Pass::kArrow, first, count);
}

void FrameBatch::addRaster(const viz::Raster& raster, const PanelMap& map) {
  if (raster.width <= 0 || raster.height <= 0 ||
      raster.texels.size() != static_cast<size_t>(raster.width) * raster.height)
    return;
  RasterItem item;
  item.width = raster.width;
  item.height = raster.height;
  item.rgba.reserve(raster.texels.size() * 4);
  auto byte = [](float v) { return static_cast<unsigned char>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255)); };
  for (const viz::Color& c : raster.texels)
    item.rgba.insert(item.rgba.end(), {byte(c.r), byte(c.g), byte(c.b), byte(c.a)});
  const viz::Vec2 lo = map.gl({static_cast<float>(raster.where.xmin), static_cast<float>(raster.where.ymin)});
  const viz::Vec2 hi = map.gl({static_cast<float>(raster.where.xmax), static_cast<float>(raster.where.ymax)});
  std::copy_n(std::initializer_list<float>{lo.x, lo.y, hi.x, hi.y}.begin(), 4, item.rect);
  rasters.push_back(std::move(item));
  push(Pass::kRaster, 0, 1);
  commands.back().raster = static_cast<int>(rasters.size()) - 1;
}

}  // namespace ambient::render
