#pragma once
// Shared by the exact-pixel render tests: a small frame whose one panel maps world units 1:1
// onto pixels (y up from the bottom), and one renderer of that size for the whole test program.
#include "render/offscreen_renderer.h"

namespace ambient::render::pixel_test {

constexpr int kW = 64, kH = 48;
const viz::Color kWhite{1, 1, 1, 1};
const viz::Color kRed{1, 0, 0, 1};

inline viz::Frame pixelFrame() {
  viz::Frame f;
  f.width = kW;
  f.height = kH;
  f.background = kWhite;
  viz::Panel p;
  p.viewport = {0, 0, kW, kH};
  p.world = {0, kW, 0, kH};
  f.panels.push_back(p);
  return f;
}

inline OffscreenRenderer& renderer() {
  static OffscreenRenderer r(RenderOptions{kW, kH, 0});
  return r;
}

}  // namespace ambient::render::pixel_test
