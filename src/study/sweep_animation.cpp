// The sweep animation: every value's metric first, then each value's run beside the curve.
#include "study/sweep_animation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <utility>

#include "study/csv_writer.h"
#include "study/errors.h"
#include "study/figure_panels.h"
#include "study/metric.h"
#include "scene/limits.h"
#include "sim/parallel.h"
#include "viz/plot_text.h"
#include "viz/style.h"

namespace ambient::study {
namespace {

// the curve's text and lines are ~2.4× the run's (a plot's 9 pt ticks read like 20 px at 1080p)
constexpr float kPlotScale = 2.4f;
// the curve's axes box at most this high for its width, centred vertically
constexpr float kPlotAspect = 0.85f;
// the value's caption, points of the run's scale
constexpr float kCaptionPt = 40;


// an axis range over the whole curve (and on x its marks and band) with room for the larger
// marker of the current value at either end: 8 % per side, in log10 units on a log axis
std::pair<double, double> paddedRange(const viz::Plot& plot, bool is_x) {
  const bool log = is_x ? plot.axes.xlog : plot.axes.ylog;
  double lo = INFINITY, hi = -INFINITY;
  auto add = [&](double v) {
    const double u = log ? (v > 0 ? std::log10(v) : NAN) : v;
    if (std::isfinite(u)) lo = std::min(lo, u), hi = std::max(hi, u);
  };
  for (const viz::PlotSeries& s : plot.series)
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) add(is_x ? s.x[i] : s.y[i]);
  if (is_x) {
    for (const viz::PlotMark& m : plot.marks) add(m.x);
    for (const viz::PlotBand& b : plot.bands) add(b.x0), add(b.x1);
  }
  if (!(lo <= hi)) lo = 0, hi = 1;
  const double d = hi > lo ? 0.08 * (hi - lo) : (lo != 0 ? 0.05 * std::abs(lo) : 0.5);
  lo -= d, hi += d;
  return log ? std::make_pair(std::pow(10.0, lo), std::pow(10.0, hi)) : std::make_pair(lo, hi);
}

// "ω = 1.23": three significant digits read better than the CSV's ten
std::string caption(const scene::SweepSpec& sweep, double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", value);
  return prettyKey(sweep.parameter) + " = " + buf;
}

}  // namespace

scene::PanelSpec sweepCurvePanel(const scene::SceneSpec& spec) {
  scene::PanelSpec p;
  const bool speed = spec.sweep.metric == "mean_forward_speed";
  p.kind = scene::PanelKind::Sweep;
  p.y = speed ? scene::SweepY::XiMean : scene::SweepY::ThetaInf;
  p.title = speed ? "mean forward speed" : "asymptotic headings";
  for (const scene::PanelSpec& f : spec.figure.panels)
    if (f.kind == scene::PanelKind::Sweep) {
      p = f;
      break;
    }
  // a drive-frequency sweep always shows where the band is
  if (spec.sweep.drive_frequency && p.x != scene::SweepX::MassRatio)
    p.marks = {scene::SweepMark::OmegaNat, scene::SweepMark::OmegaMod};
  return p;
}

viz::Plot sweepCurvePlot(const scene::SceneSpec& spec, const scene::PanelSpec& panel,
                         const std::vector<std::vector<double>>& results) {
  return sweepPlot({spec, spec.beanie(), "", panel}, results).plot;
}

double sweepCurveX(const scene::SceneSpec& spec, const scene::PanelSpec& panel, double value) {
  return panel.x == scene::SweepX::MassRatio ? value / spec.beanie().beanies.at(0).m : value;
}

SweepAnimation::SweepAnimation(const scene::SceneDocument& doc, const std::vector<std::string>& sets,
                               const scene::SceneSpec& spec,
                               const std::function<void(long, long)>& on_progress)
    : base_(spec) {
  if (!spec.sweep.present) throw UsageError(spec.path + " has no [sweep] section");
  // every value's scene, validated before any work, drawn at the base scene's (even) size
  for (double v : spec.sweep.values) {
    points_.push_back(sweepPointSpec(doc, sets, spec.sweep, v));
    points_.back().render = spec.render;
  }
  const double frames = std::lround(spec.render.sweep_seconds * spec.render.fps);
  per_value_ = static_cast<int>(std::max(2.0, frames));  // sweep_seconds·fps <= kMaxFrames (scene)
  const long total = long(per_value_) * long(points_.size());
  if (total > scene::kMaxFrames)
    throw UsageError("--sweep: " + std::to_string(points_.size()) + " sweep values of " +
                     std::to_string(per_value_) + " frames each ([render] sweep_seconds) make " +
                     std::to_string(total) + " frames, more than the " +
                     std::to_string(scene::kMaxFrames) + " frames ambient renders");
  left_w_ = spec.render.width / 2;
  plot_pt_ = kPlotScale * viz::scaleFor(spec.render.height, spec.render.scale).px_per_pt;

  // the metric of every value, in parallel
  results_.resize(points_.size());
  std::mutex progress_mutex;
  sim::parallelFor(
      static_cast<int>(points_.size()), 0, [&](int i) { results_[i] = evaluateMetric(points_[i]); },
      [&](int done, int) {
        std::lock_guard lock(progress_mutex);
        if (on_progress) on_progress(done, static_cast<long>(points_.size()));
      });

  // axes fixed over the whole sweep; the whole curve drawn invisibly under every frame so that
  // the legend keeps the corner that suits the complete sweep
  panel_ = sweepCurvePanel(spec);
  full_ = sweepCurvePlot(base_, panel_, results_);
  if (!full_.axes.xlim) full_.axes.xlim = paddedRange(full_, true);
  if (!full_.axes.ylim) full_.axes.ylim = paddedRange(full_, false);
  for (viz::PlotSeries& s : full_.series) {
    s.color = viz::withAlpha(s.color, 0);
    s.markers = false;
    s.label.clear();
  }
}

SweepAnimation::~SweepAnimation() = default;

void SweepAnimation::startValue(int k) {
  // trails no coarser than the scene's own video samples them, however short sweep_seconds is
  const scene::SceneSpec& s = points_[k];
  const Timeline own = Timeline::of(s);
  timeline_ = Timeline{};
  timeline_.t_end = s.simulate.t_end;
  timeline_.frames = per_value_;
  const double need = timeline_.t_end / ((per_value_ - 1) * own.sampleInterval());
  timeline_.substeps = std::max(4, static_cast<int>(std::ceil(need - 1e-9)));
  anim_ = makeAnimation(s, timeline_, left_w_, s.render.height);
  anim_->prepare(timeline_.t_end);
  current_ = k;
}

viz::Frame SweepAnimation::frameAt(int i) {
  const int k = std::clamp(i / per_value_, 0, static_cast<int>(points_.size()) - 1);
  if (k != current_) startValue(k);
  viz::Frame f = anim_->frameAt(timeline_.frameTime(std::min(i - k * per_value_, per_value_ - 1)));
  f.width = base_.render.width;
  addCaption(f, k);
  addCurve(f, k);
  return f;
}

void SweepAnimation::addCaption(viz::Frame& f, int k) const {
  // the value, large, at the foot of the run's half, in a panel whose world is image pixels
  const float w = static_cast<float>(f.width), h = static_cast<float>(f.height);
  const float pt = viz::scaleFor(base_.render.height, base_.render.scale).px_per_pt;
  viz::Panel px;
  px.viewport = {0, 0, w, h};
  px.world = {0, double(w), double(h), 0};
  px.clip = false;
  const float size = std::max(14.0f, kCaptionPt * pt);
  viz::addRichText(px.items, caption(base_.sweep, base_.sweep.values[k]),
                   {0.5f * left_w_, h - 0.6f * size}, size, viz::palette::kInk, {0.5f, 1});
  // a hairline between the halves
  viz::Polyline line;
  line.points = {{float(left_w_), 0}, {float(left_w_), h}};
  line.color = viz::palette::kGrid;
  line.width_px = std::max(1.0f, 1.5f * pt);
  px.items.emplace_back(std::move(line));
  f.panels.push_back(std::move(px));

  // the run's overlay box says where in the sweep it is (the scene's title names one value)
  viz::Overlay& o = f.overlay;
  o.title = "sweep " + std::to_string(k + 1) + " of " + std::to_string(points_.size());
  if (!o.visible) {
    o.visible = true;
    o.lines.clear();
    o.font_px = viz::overlayFontPx(f.height, pt);
  }
}

void SweepAnimation::addCurve(viz::Frame& f, int k) const {
  const float w = static_cast<float>(f.width), h = static_cast<float>(f.height);
  const float x0 = static_cast<float>(left_w_);
  // the whole invisible curve, the values so far on top, the current one in red
  viz::Plot plot = full_;
  const std::vector<std::vector<double>> so_far(results_.begin(), results_.begin() + k + 1);
  const viz::Plot grown = sweepPlot({base_, base_.beanie(), "", panel_}, so_far).plot;
  for (const viz::PlotSeries& s : grown.series) {
    plot.series.push_back(s);
    viz::PlotSeries now;
    now.x = {s.x.back()};
    now.y = {s.y.back()};
    now.color = viz::palette::kHighlight;
    now.line = false;
    now.markers = true;
    now.marker_pt = 2.2f * s.marker_pt;
    plot.series.push_back(now);
  }
  const float right_w = w - x0, box_h = std::min(h, std::round(kPlotAspect * right_w));
  viz::drawPlot(f, {x0, std::round(0.5f * (h - box_h)), right_w, box_h}, plot, plot_pt_);
}

}  // namespace ambient::study
