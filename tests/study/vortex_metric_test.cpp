// The vortex system's sweep metric (systems/vortex/vortex_metric.cpp): the cylinder's mean
// forward speed over the run, and a sweep of the PD controller's gain that measures it.
#include <gtest/gtest.h>

#include <cmath>

#include "scene/load_scene.h"
#include "scene/scene_error.h"
#include "study/metric.h"
#include "study/system.h"

namespace ambient {
namespace {

const std::string kScenes = std::string(AMBIENT_SOURCE_DIR) + "/scenes/";

TEST(VortexMetric, ACoastingCylinderKeepsItsSpeed) {
  // no vortices and no ejections: the body in an ideal fluid coasts at its initial velocity
  const std::string text = "[scene]\nsystem = \"vortex\"\n[body]\nu = 0.5\nv = 0.2\n[simulate]\nt_end = 4.0\n"
                           "[sweep]\nparameter = \"body.u\"\nvalues = [0.5]\n";
  const scene::SceneSpec spec = scene::SceneDocument::fromText("coast.toml", text).spec();
  const std::vector<double> m = study::evaluateMetric(spec);
  ASSERT_EQ(study::metricColumns(spec), (std::vector<std::string>{"u_mean", "T"}));
  EXPECT_NEAR(m[0], 0.5, 1e-9);  // m/s, along +x only (v does not count)
  EXPECT_DOUBLE_EQ(m[1], 4.0);
}

TEST(VortexMetric, ASweepOfTheProportionalGainMeasuresEachPoint) {
  // the scene's own sweep over ejection.kp: every point a finite speed, and the gain matters
  const scene::SceneDocument doc(kScenes + "vortex_kp_sweep.toml");
  const scene::SceneSpec spec = doc.spec({});
  ASSERT_EQ(spec.sweep.parameter, "ejection.kp");
  std::vector<double> speeds;
  for (double kp : spec.sweep.values) {
    const std::vector<double> m = study::evaluateMetric(study::sweepPointSpec(doc, {}, spec.sweep, kp));
    ASSERT_TRUE(std::isfinite(m[0])) << "kp = " << kp;
    speeds.push_back(m[0]);
  }
  // heading for (1, 1) from the origin: it moves forward, and a stronger gain moves it faster
  EXPECT_GT(speeds.front(), 0);
  EXPECT_GT(speeds.back(), speeds.front());
}

TEST(VortexMetric, AMetricTheSystemDoesNotMeasureIsRefused) {
  const std::string text = "[scene]\nsystem = \"vortex\"\n[sweep]\nparameter = \"body.u\"\nvalues = [1.0]\n"
                           "metric = \"asymptotic_headings\"\n";
  try {
    scene::SceneDocument::fromText("bad.toml", text).spec();
    FAIL() << "a beanie metric was accepted in a vortex scene";
  } catch (const scene::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("their metrics: mean_forward_speed"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ambient
