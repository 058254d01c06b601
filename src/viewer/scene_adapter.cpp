// The adapter onto today's runs and views (see scene_adapter.h).
#include "viewer/scene_adapter.h"

#include <cmath>

#include "sim/beanie_system.h"

namespace ambient::viewer {

double sampleTime(const Sample& s) {
  if (const auto* b = std::get_if<viz::BeanieSample>(&s)) return b->t;
  return std::get<VortexSample>(s).t;
}

void RunExtents::add(const Sample& s) {
  if (const auto* b = std::get_if<viz::BeanieSample>(&s)) beanie.add(*b);
  else vortex.add(std::get<VortexSample>(s).state);
}

Stepper::Stepper(const scene::SceneSpec& spec) {
  if (spec.system == scene::SystemKind::Vortex)
    vortex_ = std::make_unique<sim::VortexRun>(spec.vortex, spec.simulate.integrator());
  else
    beanie_ = std::make_unique<sim::BeanieRun>(spec.beanie, spec.simulate.integrator());
}

Stepper::~Stepper() = default;

bool Stepper::advanceTo(double t) { return beanie_ ? beanie_->advanceTo(t) : vortex_->advanceTo(t); }

Sample Stepper::sample() const {
  if (beanie_) return viz::sampleBeanies(beanie_->system(), beanie_->time(), beanie_->state());
  return VortexSample{vortex_->time(), vortex_->state()};
}

std::string Stepper::error() const {
  return beanie_ ? beanie_->status().message : vortex_->status().message;
}

long Stepper::rhsEvaluations() const {
  return beanie_ ? beanie_->rhsEvaluations() : vortex_->rhsEvaluations();
}

Picture::Picture(const scene::SceneSpec& spec, int width, int height)
    : spec_(spec), width_(width), height_(height) {
  restart();
}

Picture::~Picture() = default;

void Picture::restart() {
  // a fresh view: trails and ghosts start empty
  beanie_.reset();
  vortex_.reset();
  if (spec_.system == scene::SystemKind::Vortex) vortex_ = std::make_unique<viz::VortexView>(spec_, width_, height_);
  else beanie_ = std::make_unique<viz::BeanieView>(spec_, width_, height_);
  recorded_ = 0;
}

viz::Frame Picture::frame(const std::vector<Sample>& samples, long k, const RunExtents& extents) {
  // back in time: the trails are rebuilt from the start of the history
  if (k + 1 < recorded_) restart();
  for (; recorded_ <= k; ++recorded_) {
    const Sample& s = samples[recorded_];
    if (beanie_) beanie_->record(std::get<viz::BeanieSample>(s));
    else vortex_->record(std::get<VortexSample>(s).t, std::get<VortexSample>(s).state);
  }
  const Sample& now = samples[k];
  if (beanie_) {
    beanie_->setExtents(extents.beanie);
    return beanie_->build(std::get<viz::BeanieSample>(now));
  }
  vortex_->setExtents(extents.vortex);
  return vortex_->build(std::get<VortexSample>(now).t, std::get<VortexSample>(now).state);
}

std::vector<std::string> diagnosticColumns(const scene::SceneSpec& spec) {
  if (spec.system == scene::SystemKind::Vortex)
    return {"t", "xc", "yc", "u", "v", "n_vortices", "energy", "Lx", "Ly", "min_gap"};
  std::vector<std::string> c = {"t", "xp", "yp"};
  for (size_t i = 1; i <= spec.beanie.beanies.size(); ++i)
    for (const char* name : {"x", "y", "theta", "phi", "xi", "J_LT", "J_RW"}) c.push_back(name + std::to_string(i));
  for (const char* name : {"J_X", "J_Y", "energy", "constraint_residual"}) c.push_back(name);
  return c;
}

void diagnosticRow(const Sample& s, std::vector<double>& row) {
  // the same columns as diagnosticColumns, in its order
  if (const auto* v = std::get_if<VortexSample>(&s)) {
    const sim::VortexDiagnostics d = v->state.diagnostics();
    const auto c = v->state.centre();
    row = {v->t, c.real(), c.imag(), d.u, d.v, double(d.n_vortices), d.energy, d.Lx, d.Ly, d.min_gap};
    return;
  }
  const auto& b = std::get<viz::BeanieSample>(s);
  row = {b.t, b.platform.x(), b.platform.y()};
  for (size_t i = 0; i < b.beanies.size(); ++i) {
    const sim::BeaniePose& p = b.beanies[i];
    const double xi = p.xd * std::cos(p.theta) + p.yd * std::sin(p.theta);  // forward speed, m/s
    for (double x : {p.x, p.y, p.theta, p.phi, xi, b.diag.J_LT[i], b.diag.J_RW[i]}) row.push_back(x);
  }
  for (double x : {b.diag.J_X, b.diag.J_Y, b.diag.energy, b.diag.constraint_residual}) row.push_back(x);
}

}  // namespace ambient::viewer
