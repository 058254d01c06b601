#pragma once
// A third system added through the system interface alone (study/system.h): a point mass on a
// spring, x(t) = x0 cos(ωt) with ω = √(k/m) (exact, no integrator), drawn as a disc on a line.
// Its model, its [spring] section, its sampler, its animation and its one registration all
// live here, in the tests; nothing in src/ knows of it.
#include <cmath>
#include <memory>

#include "scene/scene_keys.h"
#include "scene/toml_section.h"
#include "study/system.h"
#include "viz/frame.h"

namespace ambient::testing {

// [spring]
struct SpringSpec {
  double k = 1;    // N/m
  double m = 1;    // kg
  double x0 = 1;   // m, the release point (at rest)
  double omega() const { return std::sqrt(k / m); }
  double x(double t) const { return x0 * std::cos(omega() * t); }
  double v(double t) const { return -x0 * omega() * std::sin(omega() * t); }
};

class SpringRun : public study::SystemRun {
 public:
  explicit SpringRun(const SpringSpec& s) : spec_(s) {}
  bool advanceTo(double t) override {
    t_ = t;
    ++evaluations_;
    return true;
  }
  std::string failure() const override { return ""; }
  long rhsEvaluations() const override { return evaluations_; }
  double time() const { return t_; }
  double x() const { return spec_.x(t_); }
  double v() const { return spec_.v(t_); }

 private:
  SpringSpec spec_;
  double t_ = 0;
  long evaluations_ = 0;
};

class SpringSampler : public study::RunSampler {
 public:
  explicit SpringSampler(const SpringSpec& s) : run_(s) {}
  const std::vector<std::string>& columns() const override { return columns_; }
  void sample(double t, std::vector<double>& row) override {
    run_.advanceTo(t);
    row = {t, run_.x(), run_.v()};
  }

 private:
  SpringRun run_;
  std::vector<std::string> columns_ = {"t", "x", "v"};
};

// the world [-2 x0, 2 x0] wide, the mass a disc of radius x0/5 on the spring's line
class SpringAnimation : public study::Animation {
 public:
  SpringAnimation(const SpringSpec& s, int w, int h) : spec_(s), run_(s), w_(w), h_(h) {}
  void prepare(double) override {}
  viz::Frame frameAt(double t) override {
    run_.advanceTo(t);
    viz::Frame f;
    f.width = w_;
    f.height = h_;
    viz::Panel p;
    p.viewport = {0, 0, float(w_), float(h_)};
    const double half_w = 2 * spec_.x0, half_h = half_w * h_ / w_;
    p.world = {-half_w, half_w, -half_h, half_h};
    viz::Polyline spring;
    spring.points = {{float(-half_w), 0}, {float(run_.x()), 0}};
    spring.color = {0.3f, 0.3f, 0.3f, 1};
    spring.width_px = 2;
    p.items.push_back(spring);
    viz::Disc mass;
    mass.center = {float(run_.x()), 0};
    mass.radius = float(spec_.x0 / 5);
    mass.fill = {0.85f, 0.2f, 0.1f, 1};
    p.items.push_back(mass);
    f.panels.push_back(p);
    return f;
  }
  long rhsEvaluations() const override { return run_.rhsEvaluations(); }

 private:
  SpringSpec spec_;
  SpringRun run_;
  int w_, h_;
};

// the system's one registration
inline void registerSpringSystem() {
  study::SystemEntry e;
  e.sections.name = "spring";
  e.sections.layers = {"mass"};
  e.sections.keys = {{"spring", "k", scene::KeyType::Number, "1", "N/m", "> 0", "stiffness"},
                     {"spring", "m", scene::KeyType::Number, "1", "kg", "> 0", "mass"},
                     {"spring", "x0", scene::KeyType::Number, "1", "m", "> 0", "release point, at rest"}};
  e.sections.read = [](scene::Section& top, scene::SceneSpec& spec) {
    scene::Section s = top.table("spring");
    SpringSpec p;
    p.k = s.number("k", p.k, scene::Range::Positive);
    p.m = s.number("m", p.m, scene::Range::Positive);
    p.x0 = s.number("x0", p.x0, scene::Range::Positive);
    s.finish();
    spec.model = p;
  };
  e.run = [](const scene::SceneSpec& s) { return std::make_unique<SpringRun>(s.modelAs<SpringSpec>()); };
  e.sampler = [](const scene::SceneSpec& s) { return std::make_unique<SpringSampler>(s.modelAs<SpringSpec>()); };
  e.animation = [](const scene::SceneSpec& s, const study::Timeline&, int w, int h) {
    return std::make_unique<SpringAnimation>(s.modelAs<SpringSpec>(), w, h);
  };
  study::registerSystem(e);
}

}  // namespace ambient::testing
