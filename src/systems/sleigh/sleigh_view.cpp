// The sleigh's animation: its own layers, "track" (the knife edge's path, grey) and "body"
// (the body as a triangle pointing along the heading, the runner as a dark bar, the centre of
// mass as a disc), the camera following it.
#include <algorithm>
#include <cmath>

#include "systems/sleigh/sleigh_parts.h"
#include "viz/frame.h"

namespace ambient::sleigh {
namespace {

constexpr double kGrid = 0.02;  // s between recorded track points

class SleighAnimation : public study::Animation {
 public:
  SleighAnimation(const scene::SceneSpec& spec, int w, int h)
      : spec_(spec.modelAs<SleighSpec>()), view_(spec.view), run_(spec_), w_(w), h_(h) {}

  void prepare(double) override {}

  viz::Frame frameAt(double t) override {
    if (t < run_.time()) run_ = SleighRun(spec_), track_.clear();
    // the track on its grid up to t, then the sleigh at t
    for (double g = double(track_.size()) * kGrid; g <= t; g = double(track_.size()) * kGrid) {
      run_.advanceTo(g);
      track_.push_back({float(run_.state()[0]), float(run_.state()[1])});
    }
    run_.advanceTo(t);
    viz::Frame f;
    f.width = w_, f.height = h_;
    viz::Panel p;
    p.viewport = {0, 0, float(w_), float(h_)};
    p.world = follow();
    if (shown("track")) drawTrack(p);
    if (shown("body")) drawSleigh(p);
    f.panels.push_back(p);
    return f;
  }
  long rhsEvaluations() const override { return run_.rhsEvaluations(); }

 private:
  // the camera follows the sleigh: centred on its centre of mass, 5 body lengths high
  viz::WorldRect follow() const {
    const SleighState& y = run_.state();
    const double half_h = 2.5 * bodyLength(), half_w = half_h * w_ / h_;
    const double cx = y[0] + spec_.b * std::cos(y[2]), cy = y[1] + spec_.b * std::sin(y[2]);
    return {cx - half_w, cx + half_w, cy - half_h, cy + half_h};
  }
  double bodyLength() const { return std::max(spec_.b, 0.1) * 1.6; }  // m
  bool shown(const char* layer) const { return !view_.layers.listed || view_.layers.has(layer); }
  void drawTrack(viz::Panel& p) const {
    viz::Polyline line;
    line.points = track_;
    line.points.push_back({float(run_.state()[0]), float(run_.state()[1])});
    line.color = {0.55f, 0.55f, 0.55f, 1};
    line.width_px = 2;
    p.items.push_back(line);
  }
  void drawSleigh(viz::Panel& p) const {
    const SleighState& y = run_.state();
    const double c = std::cos(y[2]), s = std::sin(y[2]), L = bodyLength();
    const auto at = [&](double a, double l) { return viz::Vec2{float(y[0] + a * c - l * s), float(y[1] + a * s + l * c)}; };
    viz::Polygon body;
    body.points = {at(-0.3 * L, -0.4 * L), at(1.2 * L, 0), at(-0.3 * L, 0.4 * L)};
    body.fill = {0.2f, 0.45f, 0.75f, 1};
    p.items.push_back(body);
    viz::Polyline runner;
    runner.points = {at(-0.35 * L, 0), at(0.35 * L, 0)};
    runner.color = {0.1f, 0.1f, 0.1f, 1};
    runner.width_px = 4;
    p.items.push_back(runner);
    viz::Disc com;
    com.center = at(spec_.b, 0);
    com.radius = float(0.08 * L);
    com.fill = {0.9f, 0.3f, 0.1f, 1};
    p.items.push_back(com);
  }

  SleighSpec spec_;
  scene::ViewSpec view_;
  SleighRun run_;
  std::vector<viz::Vec2> track_;
  int w_, h_;
};

}  // namespace

std::unique_ptr<study::Animation> makeSleighAnimation(const scene::SceneSpec& spec, const study::Timeline&, int w,
                                                      int h) {
  return std::make_unique<SleighAnimation>(spec, w, h);
}

}  // namespace ambient::sleigh
