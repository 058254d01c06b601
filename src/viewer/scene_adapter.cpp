// The adapter's entries: beanie and vortex (see scene_adapter.h).
#include "viewer/scene_adapter.h"

#include <cmath>
#include <functional>
#include <map>
#include <stdexcept>

#include "sim/beanie_system.h"
#include "sim/vortex_system.h"

namespace ambient::viewer {
namespace {

// what the session needs of a system: its run, sample, view and diagnostics
struct BeanieTraits {
  using Run = sim::BeanieRun;
  using View = viz::BeanieView;
  using Sample = viz::BeanieSample;
  static std::unique_ptr<Run> makeRun(const scene::SceneSpec& s) {
    return std::make_unique<Run>(s.beanie(), s.simulate.integrator());
  }
  static View makeView(const scene::SceneSpec& s, int w, int h) {
    return View(s.view, s.beanie(), s.title, s.render.scale, w, h);
  }
  static Sample sample(const Run& r) { return viz::sampleBeanies(r.system(), r.time(), r.state()); }
  static void setExtents(View& v, const RunExtents& e) { v.setExtents(e.beanie); }
  static std::string error(const Run& r) { return r.status().message; }
  static bool continueWith(Run& r, const scene::SceneSpec& s) { return r.continueWith(s.beanie()); }
  static std::vector<std::string> columns(const scene::SceneSpec& spec) {
    std::vector<std::string> c = {"t", "xp", "yp"};
    for (size_t i = 1; i <= spec.beanie().beanies.size(); ++i)
      for (const char* name : {"x", "y", "theta", "phi", "xi", "J_LT", "J_RW"}) c.push_back(name + std::to_string(i));
    for (const char* name : {"J_X", "J_Y", "energy", "constraint_residual"}) c.push_back(name);
    return c;
  }
};

struct VortexTraits {
  using Run = sim::VortexRun;
  using View = viz::VortexView;
  using Sample = viz::VortexSample;
  static std::unique_ptr<Run> makeRun(const scene::SceneSpec& s) {
    return std::make_unique<Run>(s.vortex(), s.simulate.integrator());
  }
  static View makeView(const scene::SceneSpec& s, int w, int h) {
    return View(s.view, s.vortex().ejection, s.title, s.render.scale, w, h);
  }
  static Sample sample(const Run& r) { return {r.time(), r.state()}; }
  static void setExtents(View& v, const RunExtents& e) { v.setExtents(e.vortex); }
  static std::string error(const Run& r) { return r.status().message; }
  static bool continueWith(Run& r, const scene::SceneSpec& s) { return r.continueWith(s.vortex()); }
  static std::vector<std::string> columns(const scene::SceneSpec&) {
    return {"t", "xc", "yc", "u", "v", "n_vortices", "energy", "Lx", "Ly", "min_gap"};
  }
};

template <class T>
class StepperOf : public Stepper {
 public:
  explicit StepperOf(const scene::SceneSpec& spec) : run_(T::makeRun(spec)) {}
  bool advanceTo(double t) override { return run_->advanceTo(t); }
  Sample sample() const override { return T::sample(*run_); }
  std::string error() const override { return T::error(*run_); }
  long rhsEvaluations() const override { return run_->rhsEvaluations(); }
  double stepSize() const override { return run_->lastStepSize(); }
  bool continueWith(const scene::SceneSpec& spec) override { return T::continueWith(*run_, spec); }

 private:
  std::unique_ptr<typename T::Run> run_;
};

template <class T>
class PictureOf : public Picture {
 public:
  PictureOf(const scene::SceneSpec& spec, int w, int h) : view_(T::makeView(spec, w, h)), width_(w), height_(h) {}

  viz::Frame frame(const std::vector<Sample>& samples, long k, const RunExtents& extents) override {
    // the view's history takes the samples it has not seen; going back needs nothing, as the
    // views draw the trails of the samples up to t
    for (; recorded_ <= k; ++recorded_) history_.add(std::get<typename T::Sample>(samples[recorded_]));
    T::setExtents(view_, extents);
    return view_.build(history_, std::get<typename T::Sample>(samples[k]).t);
  }
  int width() const override { return width_; }
  int height() const override { return height_; }

 private:
  typename T::View view_;
  viz::History<typename T::Sample> history_;
  long recorded_ = 0;  // samples [0, recorded_) are in history_
  int width_, height_;
};

struct Entry {
  std::function<std::unique_ptr<Stepper>(const scene::SceneSpec&)> stepper;
  std::function<std::unique_ptr<Picture>(const scene::SceneSpec&, int, int)> picture;
  std::function<std::vector<std::string>(const scene::SceneSpec&)> columns;
};

template <class T>
Entry entryOf() {
  return {[](const scene::SceneSpec& s) { return std::make_unique<StepperOf<T>>(s); },
          [](const scene::SceneSpec& s, int w, int h) { return std::make_unique<PictureOf<T>>(s, w, h); },
          &T::columns};
}

// the one registration per system of the viewer, by [scene] system name
const Entry& entry(const scene::SceneSpec& spec) {
  static const std::map<std::string, Entry> entries = {{"beanie", entryOf<BeanieTraits>()},
                                                       {"vortex", entryOf<VortexTraits>()}};
  auto it = entries.find(spec.system);
  if (it == entries.end()) throw std::runtime_error("ambient view cannot show a '" + spec.system + "' system yet");
  return it->second;
}

}  // namespace

double sampleTime(const Sample& s) {
  return std::visit([](const auto& x) { return x.t; }, s);
}

void RunExtents::add(const Sample& s) {
  if (const auto* b = std::get_if<viz::BeanieSample>(&s)) beanie.add(*b);
  else vortex.add(std::get<viz::VortexSample>(s).t, std::get<viz::VortexSample>(s).state);
}

std::unique_ptr<Stepper> makeStepper(const scene::SceneSpec& spec) { return entry(spec).stepper(spec); }

std::unique_ptr<Picture> makePicture(const scene::SceneSpec& spec, int width, int height) {
  return entry(spec).picture(spec, width, height);
}

std::vector<std::string> diagnosticColumns(const scene::SceneSpec& spec) { return entry(spec).columns(spec); }

void diagnosticRow(const Sample& s, std::vector<double>& row) {
  // the same columns as diagnosticColumns, in its order
  if (const auto* v = std::get_if<viz::VortexSample>(&s)) {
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
