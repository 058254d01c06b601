// Arrow grids, marching-squares contours and colour bars for flow fields.
#include "systems/vortex/flow_field.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "viz/style.h"

namespace ambient::viz {

std::pair<double, double> addArrowGrid(std::vector<Item>& items, const WorldRect& r,
                                       const VelocityField& velocity, const Inside& skip,
                                       const ArrowGridOptions& o) {
  // cell size from the number of columns; rows keep cells square unless given
  const double w = r.xmax - r.xmin, h = r.ymax - r.ymin;
  const int nx = std::max(1, o.nx);
  const int ny = o.ny > 0 ? o.ny : std::max(1, static_cast<int>(std::lround(nx * h / w)));
  const double cw = w / nx, ch = h / ny;
  ArrowField field;
  field.length = static_cast<float>(0.72 * std::min(cw, ch));
  field.shaft_px = o.shaft_px;
  field.head_px = o.head_px;
  std::vector<double> speeds;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const std::complex<double> z(r.xmin + (i + 0.5) * cw, r.ymin + (j + 0.5) * ch);
      if (skip && skip(z)) continue;
      const std::complex<double> u = velocity(z);
      const double s = std::abs(u);
      if (!(s > 1e-300) || !std::isfinite(s)) continue;
      // the arrow is centred on the cell: its base half a length behind the centre
      const std::complex<double> d = u / s;
      Arrow a;
      a.dir = {float(d.real()), float(d.imag())};
      a.base = {float(z.real() - 0.5 * field.length * d.real()),
                float(z.imag() - 0.5 * field.length * d.imag())};
      a.color = o.color;
      field.arrows.push_back(a);
      speeds.push_back(s);
    }
  }
  // colour by log speed between robust limits (2nd and 98th percentile)
  double lo = o.speed_min, hi = o.speed_max;
  if (!speeds.empty() && lo <= 0 && hi <= 0) {
    std::vector<double> sorted = speeds;
    std::sort(sorted.begin(), sorted.end());
    lo = sorted[sorted.size() * 2 / 100];
    hi = sorted[std::min(sorted.size() - 1, sorted.size() * 98 / 100)];
    if (hi <= lo) hi = lo * 10 + 1e-12;
  }
  if (o.speed_color && lo > 0) {
    const double l0 = std::log(lo), l1 = std::log(hi);
    for (size_t k = 0; k < field.arrows.size(); ++k)
      field.arrows[k].color = viridis(float((std::log(speeds[k]) - l0) / (l1 - l0)));
  }
  items.emplace_back(std::move(field));
  return {lo, hi};
}

void addContours(std::vector<Item>& items, const WorldRect& r, const ScalarField& psi,
                 const Inside& skip, int nx, int ny, int levels, Color color, float width_px) {
  // sample ψ on the grid corners; skipped corners (inside the body) break contours there
  const double dx = (r.xmax - r.xmin) / nx, dy = (r.ymax - r.ymin) / ny;
  std::vector<double> v((nx + 1) * (ny + 1));
  std::vector<char> bad(v.size(), 0);
  std::vector<double> finite;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const std::complex<double> z(r.xmin + i * dx, r.ymin + j * dy);
      const size_t k = j * (nx + 1) + i;
      bad[k] = (skip && skip(z)) ? 1 : 0;
      v[k] = bad[k] ? 0 : psi(z);
      if (!bad[k] && std::isfinite(v[k])) finite.push_back(v[k]);
      else bad[k] = 1;
    }
  if (finite.size() < 4) return;
  // levels evenly spaced between robust limits, so a vortex core does not swallow them all
  std::sort(finite.begin(), finite.end());
  const double lo = finite[finite.size() / 50], hi = finite[finite.size() - 1 - finite.size() / 50];
  Polyline segs;  // one polyline per segment would be slow to batch; emit pairs
  for (int l = 1; l <= levels; ++l) {
    const double c = lo + (hi - lo) * l / (levels + 1);
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const size_t k00 = j * (nx + 1) + i, k10 = k00 + 1, k01 = k00 + nx + 1, k11 = k01 + 1;
        if (bad[k00] || bad[k10] || bad[k01] || bad[k11]) continue;
        // edge crossings of the cell (bottom, right, top, left)
        const double x0 = r.xmin + i * dx, y0 = r.ymin + j * dy;
        Vec2 pts[4];
        int n = 0;
        auto edge = [&](double a, double b, Vec2 pa, Vec2 pb) {
          if ((a < c) == (b < c)) return;
          const float f = float((c - a) / (b - a));
          pts[n++] = {pa.x + f * (pb.x - pa.x), pa.y + f * (pb.y - pa.y)};
        };
        const Vec2 p00{float(x0), float(y0)}, p10{float(x0 + dx), float(y0)},
            p01{float(x0), float(y0 + dy)}, p11{float(x0 + dx), float(y0 + dy)};
        edge(v[k00], v[k10], p00, p10);
        edge(v[k10], v[k11], p10, p11);
        edge(v[k11], v[k01], p11, p01);
        edge(v[k01], v[k00], p01, p00);
        for (int s = 0; s + 1 < n; s += 2) {
          Polyline seg;
          seg.points = {pts[s], pts[s + 1]};
          seg.color = color;
          seg.width_px = width_px;
          items.emplace_back(std::move(seg));
        }
      }
  }
}

void addColorBar(Frame& frame, const PixelRect& where, double vmin, double vmax,
                 const std::string& label, float text_px) {
  // a panel of its own in pixel-like world units: y from 0 (bottom) to 1 (top)
  Panel p;
  p.viewport = where;
  p.world = {0, 1, 0, 1};
  Raster bar;
  bar.where = {0, 1, 0, 1};
  bar.width = 1;
  bar.height = 64;
  for (int k = 0; k < bar.height; ++k) bar.texels.push_back(viridis(1.0f - float(k) / (bar.height - 1)));
  p.items.emplace_back(std::move(bar));
  Polyline frame_line;
  frame_line.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  frame_line.closed = true;
  frame_line.color = palette::kInk;
  frame_line.width_px = 1.0f;
  p.items.emplace_back(std::move(frame_line));
  char buf[32];
  auto text = [&](const std::string& s, float y, Vec2 anchor) {
    Text t;
    t.text = s;
    t.pos = {where.x + where.w + 0.4f * text_px, y};
    t.pos_px = true;
    t.size_px = text_px;
    t.color = palette::kInk;
    t.anchor = anchor;
    p.items.emplace_back(std::move(t));
  };
  std::snprintf(buf, sizeof buf, "%.3g", vmax);
  text(buf, where.y, {0, 0});
  std::snprintf(buf, sizeof buf, "%.3g", vmin);
  text(buf, where.y + where.h, {0, 1});
  Text l;
  l.text = label;
  l.pos = {where.x + 0.5f * where.w, where.y - 0.4f * text_px};
  l.pos_px = true;
  l.size_px = text_px;
  l.color = palette::kInk;
  l.anchor = {0.5f, 1};
  p.items.emplace_back(std::move(l));
  frame.panels.push_back(std::move(p));
}

}  // namespace ambient::viz
