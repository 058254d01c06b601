// What a figure's legend and a video's overlay say: one entry per visible line, proper names,
// and times with their unit.
#include <gtest/gtest.h>

#include <set>

#include "scene/load_scene.h"
#include "study/animation.h"
#include "study/figure_panels.h"

namespace ambient {
namespace {

const std::string kScenes = std::string(AMBIENT_SOURCE_DIR) + "/scenes/";

viz::PlotSeries series(std::string label, std::vector<double> y) {
  viz::PlotSeries s;
  s.label = std::move(label);
  s.x = {0, 1, 2, 3};
  s.y = std::move(y);
  return s;
}

TEST(Legend, LinesOnTopOfEachOtherShareOneUniqueEntry) {
  // fig5_7's case: two runs, x_c and y_c of the second run coinciding
  viz::Plot plot;
  plot.series = {series("a, x_c", {0, 1, 1.6, 1.6}), series("a, y_c", {0, 1, 1.5, 1.58}),
                 series("b, x_c", {0, 0.5, 0.8, 0.93}), series("b, y_c", {0, 0.5, 0.8, 0.931})};
  plot.series[3].color = {1, 0, 0, 1};
  study::mergeCoincidentSeries(plot, {"x_c", "y_c", "x_c", "y_c"}, {0, 0, 1, 1});
  std::set<std::string> entries;
  int listed = 0;
  for (const viz::PlotSeries& s : plot.series)
    if (!s.label.empty()) entries.insert(s.label), ++listed;
  EXPECT_EQ(listed, 3) << "the two apart lines keep their entries, the coinciding pair shares one";
  EXPECT_EQ(entries.size(), 3u) << "legend entries are unique";
  EXPECT_TRUE(entries.count("b, x_c ≈ y_c"));
  EXPECT_EQ(plot.series[3].color.r, plot.series[2].color.r) << "the hidden line takes the visible one's colour";
  EXPECT_EQ(plot.series[3].y.size(), 4u) << "its data stay";
}

TEST(Legend, Fig5_7NamesTheColumnsAsItsAxisDoes) {
  const std::vector<std::string> sets = {"simulate.t_end=5"};
  const scene::SceneDocument doc(kScenes + "fig5_7_pd_control.toml");
  const scene::SceneSpec spec = doc.spec(sets);
  const study::PanelPlot p = study::buildPanel({doc, sets, spec, spec.figure.panels[0], 1, 1.5f, 1.0});
  std::set<std::string> entries;
  for (const viz::PlotSeries& s : p.plot.series) {
    if (s.label.empty()) continue;
    EXPECT_EQ(s.label.find("xc"), std::string::npos) << s.label;
    EXPECT_EQ(s.label.find("yc"), std::string::npos) << s.label;
    EXPECT_TRUE(entries.insert(s.label).second) << "twice in the legend: " << s.label;
  }
  EXPECT_FALSE(entries.empty());
}

// the overlay's time line of a scene's frame at t
std::string overlayTime(const std::string& scene, double t) {
  const scene::SceneSpec spec = scene::loadScene(kScenes + scene, {"render.width=320", "render.height=180"});
  const study::Timeline tl = study::Timeline::of(spec);
  auto anim = study::makeAnimation(spec, tl, 320, 180);
  anim->prepare(tl.t_end);
  const viz::Frame f = anim->frameAt(t);
  return f.overlay.lines.empty() ? "" : f.overlay.lines.front();
}

TEST(Overlay, TimesCarryTheirUnit) {
  EXPECT_EQ(overlayTime("fig5_4_impact_flow.toml", 2), "t = 2.00 s");
  EXPECT_EQ(overlayTime("beanie_passive.toml", 5), "t = 5.00 s");
}

}  // namespace
}  // namespace ambient
