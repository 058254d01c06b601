// The renderer benchmark behind `ambient bench`.
#include "bench/render_bench.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "render/offscreen_renderer.h"

namespace ambient::render {
namespace {

// twelve spiralling trails of 250 points, fading out towards their tails
void addTrails(viz::Panel& p) {
  for (int k = 0; k < 12; ++k) {
    viz::Polyline l;
    l.width_px = 2;
    for (int i = 0; i < 250; ++i) {
      const float s = i / 250.0f, a = 6.0f * s + k * 0.52f, r = 0.2f + 0.75f * s;
      l.points.push_back({r * std::cos(a), r * std::sin(a)});
      l.colors.push_back({0.1f + 0.07f * k, 0.3f, 0.8f, k % 2 ? 1.0f : 0.2f + 0.8f * s});
    }
    p.items.push_back(std::move(l));
  }
}

// a grid of 50 x 40 arrows in a rotating field
void addArrows(viz::Panel& p) {
  viz::ArrowField f;
  f.length = 0.035f;
  for (int j = 0; j < 40; ++j)
    for (int i = 0; i < 50; ++i) {
      const float x = -1 + 2 * (i + 0.5f) / 50, y = -1 + 2 * (j + 0.5f) / 40;
      const float a = std::atan2(y, x) + 1.5708f;
      f.arrows.push_back({{x, y}, {std::cos(a), std::sin(a)}, {0.4f, 0.4f, 0.45f, 1}});
    }
  p.items.push_back(std::move(f));
}

void addBodies(viz::Panel& p) {
  // the platform, three bodies and 50 vortices
  viz::Polyline rim;
  for (int i = 0; i < 64; ++i) rim.points.push_back({std::cos(i * 0.0982f), std::sin(i * 0.0982f)});
  rim.closed = true;
  rim.width_px = 3;
  rim.color = {0.1f, 0.1f, 0.1f, 1};
  p.items.push_back(std::move(rim));
  for (int b = 0; b < 3; ++b) {
    const float cx = -0.5f + 0.5f * b, cy = 0.3f;
    p.items.push_back(viz::Polygon{{{cx - 0.08f, cy - 0.05f}, {cx + 0.08f, cy - 0.05f},
                                    {cx + 0.02f, cy}, {cx + 0.08f, cy + 0.05f}, {cx - 0.08f, cy + 0.05f}},
                                   {0.8f, 0.3f, 0.2f, 0.9f}});
  }
  for (int i = 0; i < 50; ++i)
    p.items.push_back(viz::Disc{{0.9f * std::cos(i * 0.7f) * (i / 50.0f), 0.9f * std::sin(i * 0.7f) * (i / 50.0f)},
                                4, true, {0.9f, 0.7f, 0.1f, 1}, {0, 0, 0, 1}, 1});
}

}  // namespace

viz::Frame benchmarkFrame(int width, int height) {
  viz::Frame f;
  f.width = width;
  f.height = height;
  viz::Panel p;
  const float side = 0.9f * height;
  p.viewport = {0.5f * (width - side), 0.05f * height, side, side};
  p.world = {-1, 1, -1, 1};
  p.background = {0.97f, 0.97f, 0.97f, 1};
  addArrows(p);
  addTrails(p);
  addBodies(p);
  for (int i = 0; i <= 4; ++i) {
    viz::Text t;
    t.text = std::to_string(-1 + 0.5 * i).substr(0, 4);
    t.pos = {-1 + 0.5f * i, -1};
    t.size_px = 14;
    t.anchor = {0.5f, 0};
    p.items.push_back(t);
  }
  f.panels.push_back(std::move(p));
  f.overlay = {true, "beanies", {"t = 12.50 s", "E = 0.731 J", "step = 1.2e-3 s"}, {0, 0}, 18};
  return f;
}

double benchmarkScene(int width, int height, int frames, int msaa) {
  OffscreenRenderer r(RenderOptions{width, height, msaa});
  const viz::Frame f = benchmarkFrame(width, height);
  image::Image img(width, height);
  r.draw(f, img);

  // per-frame wall time of draw + read back, averaged
  double draw = 0, read = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < frames; ++i) {
    r.draw(f, img);
    draw += r.lastDrawMs();
    read += r.lastReadbackMs();
  }
  const double total =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const int n = frames > 0 ? frames : 1;
  std::printf("render %dx%d msaa %d: %.2f ms/frame (draw %.2f, read back %.2f) over %d frames\n",
              width, height, msaa, total / n, draw / n, read / n, frames);
  return total / n;
}

}  // namespace ambient::render
