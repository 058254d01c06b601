// viz::Frame -> cairo paths. Each item follows its GL counterpart (render/frame_batch.cpp and
// the shaders): widths in px, round caps and joins, dashes on/off by the dash length along the
// line, discs with an inner outline ring, arrows as shaft box plus triangular head.
#include "vector/frame_painter.h"

#include <algorithm>
#include <cmath>
#include <variant>

#include "vector/font_face.h"
#include "viz/simplify.h"

namespace ambient::vector {
namespace {

// world -> image pixels (top-left origin) for one panel
struct PixelMap {
  double sx, sy, x0, y0;  // px = (x0 + (wx - xmin) sx, y0 - (wy - ymin) sy)
  double xmin, ymin;
  explicit PixelMap(const viz::Panel& p)
      : sx(p.viewport.w / (p.world.xmax - p.world.xmin)),
        sy(p.viewport.h / (p.world.ymax - p.world.ymin)),
        x0(p.viewport.x),
        y0(p.viewport.y + p.viewport.h),
        xmin(p.world.xmin),
        ymin(p.world.ymin) {}
  viz::Vec2 px(viz::Vec2 w) const {
    return {static_cast<float>(x0 + (w.x - xmin) * sx), static_cast<float>(y0 - (w.y - ymin) * sy)};
  }
};

void setColor(cairo_t* cr, const viz::Color& c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

// the viewport rounded to whole pixels, as the GL scissor box
void pixelRect(cairo_t* cr, const viz::PixelRect& r) {
  const double x0 = std::lround(r.x), x1 = std::lround(r.x + r.w);
  const double y0 = std::lround(r.y), y1 = std::lround(r.y + r.h);
  cairo_rectangle(cr, x0, y0, std::max(0.0, x1 - x0), std::max(0.0, y1 - y0));
}

// a multi-coloured line: one segment at a time, each a gradient between its ends
void paintGradientLine(cairo_t* cr, const std::vector<viz::Vec2>& pts, const viz::Polyline& line) {
  const size_t n = pts.size();
  const size_t segments = n == 1 ? 1 : (line.closed && n > 2 ? n : n - 1);
  for (size_t i = 0; i < segments; ++i) {
    const size_t j = n == 1 ? 0 : (i + 1) % n;
    const viz::Vec2 a = pts[i], b = pts[j];
    const viz::Color &ca = line.colors[i], &cb = line.colors[j];
    cairo_pattern_t* g = cairo_pattern_create_linear(a.x, a.y, b.x, b.y);
    cairo_pattern_add_color_stop_rgba(g, 0, ca.r, ca.g, ca.b, ca.a);
    cairo_pattern_add_color_stop_rgba(g, 1, cb.r, cb.g, cb.b, cb.a);
    cairo_set_source(cr, g);
    cairo_move_to(cr, a.x, a.y);
    cairo_line_to(cr, b.x, b.y);
    cairo_stroke(cr);
    cairo_pattern_destroy(g);
  }
}

void paintPolyline(cairo_t* cr, const viz::Polyline& line, const PixelMap& map) {
  const size_t n = line.points.size();
  if (n == 0 || line.width_px <= 0) return;
  std::vector<viz::Vec2> pts;
  pts.reserve(n);
  for (const viz::Vec2& p : line.points) pts.push_back(map.px(p));

  cairo_set_line_width(cr, line.width_px);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  // the GL dash cuts each dash square across the line; caps stay round on solid lines
  cairo_set_line_cap(cr, line.dash_px > 0 ? CAIRO_LINE_CAP_BUTT : CAIRO_LINE_CAP_ROUND);
  if (line.dash_px > 0) {
    const double dash[2] = {line.dash_px, line.dash_px};
    cairo_set_dash(cr, dash, 2, 0);
  }
  if (line.colors.size() == n) {
    paintGradientLine(cr, pts, line);
  } else {
    // one path, so a translucent line blends once where it meets itself; an open solid line
    // keeps only the points that show (within 0.01 px, as the GL path): a trail sampled for
    // the integrator shrinks from thousands of points to hundreds
    std::vector<int> kept;
    if (n > 2 && !line.closed && line.dash_px <= 0) viz::keepVisiblePoints(pts, 0.01f, kept);
    else
      for (size_t i = 0; i < n; ++i) kept.push_back(static_cast<int>(i));
    cairo_move_to(cr, pts[0].x, pts[0].y);
    for (size_t k = 1; k < kept.size(); ++k) cairo_line_to(cr, pts[kept[k]].x, pts[kept[k]].y);
    if (n == 1) cairo_line_to(cr, pts[0].x, pts[0].y);  // a dot: the round cap of a point
    if (line.closed && n > 2) cairo_close_path(cr);
    setColor(cr, line.color);
    cairo_stroke(cr);
  }
  cairo_set_dash(cr, nullptr, 0, 0);
}

void paintPolygon(cairo_t* cr, const viz::Polygon& poly, const PixelMap& map) {
  if (poly.points.size() < 3) return;
  for (const viz::Vec2& w : poly.points) {
    const viz::Vec2 p = map.px(w);
    cairo_line_to(cr, p.x, p.y);
  }
  cairo_close_path(cr);
  setColor(cr, poly.fill);
  cairo_fill(cr);
}

void paintDisc(cairo_t* cr, const viz::Disc& disc, const PixelMap& map) {
  // world radii scale by the mean of the axis scales, as in the GL path
  const double r = disc.radius_px ? disc.radius : disc.radius * std::sqrt(std::abs(map.sx * map.sy));
  const viz::Vec2 c = map.px(disc.center);
  const double ring = disc.outline_px > 0 ? std::min<double>(disc.outline_px, r) : 0;
  // the ring replaces the fill where it lies (the shader mixes, it does not blend): under a
  // translucent ring the fill stops at the ring's inner edge
  const double fill_r = ring > 0 && disc.outline.a < 1 ? r - ring : r;
  cairo_new_sub_path(cr);
  cairo_arc(cr, c.x, c.y, fill_r, 0, 2 * M_PI);
  setColor(cr, disc.fill);
  cairo_fill(cr);
  if (ring <= 0 || disc.outline.a <= 0) return;
  cairo_new_sub_path(cr);
  cairo_arc(cr, c.x, c.y, r - 0.5 * ring, 0, 2 * M_PI);
  cairo_set_line_width(cr, ring);
  setColor(cr, disc.outline);
  cairo_stroke(cr);
}

void paintArrows(cairo_t* cr, const viz::ArrowField& field, const PixelMap& map) {
  for (const viz::Arrow& arrow : field.arrows) {
    // direction and length in pixels (y down); the head takes at most 60 % of a short arrow
    const double dx = arrow.dir.x * map.sx, dy = -arrow.dir.y * map.sy;
    const double norm = std::hypot(dx, dy);
    if (norm <= 0) continue;
    const double len = field.length * norm, head = std::min<double>(field.head_px, 0.6 * len);
    const double shaft = 0.5 * field.shaft_px, half_head = 0.4 * head, neck = len - head;
    const viz::Vec2 b = map.px(arrow.base);
    cairo_matrix_t frame;  // local x along the arrow, y across it
    cairo_matrix_init(&frame, dx / norm, dy / norm, -dy / norm, dx / norm, b.x, b.y);
    cairo_save(cr);
    cairo_transform(cr, &frame);
    // shaft box to half-way into the head, and the head: one path, both turning the same
    // way (non-zero winding fills the overlap), so the union blends once
    cairo_rectangle(cr, 0, -shaft, neck + 0.5 * head, 2 * shaft);
    cairo_move_to(cr, neck, -half_head);
    cairo_line_to(cr, len, 0);
    cairo_line_to(cr, neck, half_head);
    cairo_close_path(cr);
    cairo_restore(cr);
    setColor(cr, arrow.color);
    cairo_fill(cr);
  }
}

void paintRaster(cairo_t* cr, const viz::Raster& raster, const PixelMap& map) {
  if (raster.width <= 0 || raster.height <= 0 ||
      raster.texels.size() != static_cast<size_t>(raster.width) * raster.height)
    return;
  // texels into a premultiplied ARGB image, row 0 = top
  cairo_surface_t* img = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, raster.width, raster.height);
  cairo_surface_flush(img);
  unsigned char* data = cairo_image_surface_get_data(img);
  const int stride = cairo_image_surface_get_stride(img);
  auto byte = [](float v) { return static_cast<uint32_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255)); };
  for (int y = 0; y < raster.height; ++y)
    for (int x = 0; x < raster.width; ++x) {
      const viz::Color& c = raster.texels[static_cast<size_t>(y) * raster.width + x];
      const float a = std::clamp(c.a, 0.0f, 1.0f);
      reinterpret_cast<uint32_t*>(data + y * stride)[x] =
          byte(a) << 24 | byte(c.r * a) << 16 | byte(c.g * a) << 8 | byte(c.b * a);
    }
  cairo_surface_mark_dirty(img);

  // stretched over its world rectangle, linearly filtered and clamped at the edges like the
  // GL texture
  const viz::Vec2 tl = map.px({static_cast<float>(raster.where.xmin), static_cast<float>(raster.where.ymax)});
  const viz::Vec2 br = map.px({static_cast<float>(raster.where.xmax), static_cast<float>(raster.where.ymin)});
  cairo_save(cr);
  cairo_rectangle(cr, tl.x, tl.y, br.x - tl.x, br.y - tl.y);
  cairo_clip(cr);
  cairo_translate(cr, tl.x, tl.y);
  cairo_scale(cr, (br.x - tl.x) / raster.width, (br.y - tl.y) / raster.height);
  cairo_set_source_surface(cr, img, 0, 0);
  cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_BILINEAR);
  cairo_pattern_set_extend(cairo_get_source(cr), CAIRO_EXTEND_PAD);
  cairo_paint(cr);
  cairo_restore(cr);
  cairo_surface_destroy(img);
}

// the panel's geometry in order (its texts are placed into `texts`)
void paintPanel(cairo_t* cr, const viz::Panel& panel, std::vector<TextPlacement>& texts) {
  const PixelMap map(panel);
  if (panel.background.a > 0) {
    pixelRect(cr, panel.viewport);
    setColor(cr, panel.background);
    cairo_fill(cr);
  }
  cairo_save(cr);
  if (panel.clip) {
    pixelRect(cr, panel.viewport);
    cairo_clip(cr);
  }
  for (const viz::Item& item : panel.items) {
    if (auto* l = std::get_if<viz::Polyline>(&item)) paintPolyline(cr, *l, map);
    else if (auto* g = std::get_if<viz::Polygon>(&item)) paintPolygon(cr, *g, map);
    else if (auto* d = std::get_if<viz::Disc>(&item)) paintDisc(cr, *d, map);
    else if (auto* a = std::get_if<viz::ArrowField>(&item)) paintArrows(cr, *a, map);
    else if (auto* r = std::get_if<viz::Raster>(&item)) paintRaster(cr, *r, map);
    else if (auto* t = std::get_if<viz::Text>(&item))
      texts.push_back(placeText(*t, t->pos_px ? t->pos : map.px(t->pos), embeddedFace()));
  }
  cairo_restore(cr);
}

}  // namespace

void paintText(cairo_t* cr, const TextPlacement& text) {
  if (text.lines.empty()) return;
  cairo_save(cr);
  setUnhintedFont(cr, text.em_px, embeddedFace());
  if (text.vertical) {
    cairo_translate(cr, text.pivot.x, text.pivot.y);
    cairo_rotate(cr, -M_PI / 2);
    cairo_translate(cr, -text.pivot.x, -text.pivot.y);
  }
  setColor(cr, text.color);
  for (const TextLine& line : text.lines) {
    cairo_move_to(cr, line.origin.x, line.origin.y);
    cairo_show_text(cr, line.text.c_str());
  }
  cairo_restore(cr);
}

std::vector<TextPlacement> paintFrame(cairo_t* cr, const viz::Frame& frame, TextMode mode) {
  // the frame's background, then each panel; text on top of all geometry, as in the PNG
  cairo_save(cr);
  cairo_rectangle(cr, 0, 0, frame.width, frame.height);
  cairo_clip(cr);
  setColor(cr, frame.background);
  cairo_paint(cr);
  std::vector<TextPlacement> texts;
  for (const viz::Panel& panel : frame.panels) paintPanel(cr, panel, texts);
  if (mode == TextMode::kGlyphs)
    for (const TextPlacement& t : texts) paintText(cr, t);
  cairo_restore(cr);
  return texts;
}

}  // namespace ambient::vector
