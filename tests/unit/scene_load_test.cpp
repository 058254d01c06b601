// Scene loading: good files give the values written in them (defaults elsewhere), and --set
// overrides replace numbers, strings, booleans, arrays and [[beanie]] entries by number.
#include <gtest/gtest.h>

#include "temp_dir_test.h"
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "scene/load_scene.h"

namespace fs = std::filesystem;
using namespace ambient;
using scene::loadScene;
using scene::SceneDocument;
using scene::SceneSpec;

namespace {

// a fresh directory per test for the scene files it writes
class SceneLoadTest : public ambient::testing::TempDirTest {
 protected:
  std::string write(const std::string& name, const std::string& text) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
};

const char* kTwoBeanies = R"(
[scene]
title = "two beanies"
system = "beanie"

[platform]
M = 3.5
drive = "servo"
amplitude = 0.25
omega = 2
target = 2

[[beanie]]
m = 2
B = 0.5
C = 0.75
a = 0.3
k = 4
phi = 0.1
color = "#ff000080"
label = "left"

[[beanie]]
m = 1.5
x = 1
y = -2
theta = 0.5
phid = 3
color = [0, 0.5, 1]

[simulate]
t_end = 12.5
rtol = 1e-6
atol = 1e-9

[render]
width = 640
height = 360
fps = 24
duration = 5
at = 3
crf = 28
preset = "medium"
msaa = 4
png = "small"

[view]
frame = "platform"
camera = "fixed"
center = [1.5, -0.5]
span = 8
layers = ["platform", "beanie"]
ghosts = 3
overlay = false
background = "#000000"
)";

}  // namespace

// the shipped example scene loads with the values written in it
TEST_F(SceneLoadTest, ExampleSceneHasItsValues) {
  const SceneSpec s = loadScene(AMBIENT_SOURCE_DIR "/scenes/beanie_passive.toml");
  EXPECT_EQ(s.title, "Chaplygin beanie on a free platform");
  EXPECT_EQ(s.system, "beanie");
  ASSERT_EQ(s.beanie().beanies.size(), 1u);
  ASSERT_EQ(s.beanie().starts.size(), 1u);
  EXPECT_DOUBLE_EQ(s.beanie().platform.M, 1.0);
  EXPECT_EQ(s.beanie().platform.drive, sim::PlatformDrive::Free);
  EXPECT_DOUBLE_EQ(s.beanie().starts[0].phi, 1.0);
  EXPECT_DOUBLE_EQ(s.simulate.t_end, 30.0);
  EXPECT_DOUBLE_EQ(s.simulate.rtol, 1e-9);
  EXPECT_DOUBLE_EQ(s.simulate.atol, 1e-11);
  EXPECT_EQ(s.render.width, 1280);
  EXPECT_EQ(s.render.height, 720);
  EXPECT_DOUBLE_EQ(s.render.duration, 12.0);
  EXPECT_EQ(s.view.frame, "world");
  EXPECT_FALSE(s.sweep.present);
  EXPECT_TRUE(s.overrides.empty());
}

// every section's values arrive in the spec, integers accepted as numbers
TEST_F(SceneLoadTest, AllBeanieSectionsAreRead) {
  const SceneSpec s = loadScene(write("two.toml", kTwoBeanies));
  const auto& p = s.beanie().platform;
  EXPECT_DOUBLE_EQ(p.M, 3.5);
  EXPECT_EQ(p.drive, sim::PlatformDrive::Servo);
  EXPECT_DOUBLE_EQ(p.amplitude, 0.25);
  EXPECT_DOUBLE_EQ(p.omega, 2.0);
  EXPECT_EQ(p.target, 1);  // 1-based in the file, 0-based in the model
  ASSERT_EQ(s.beanie().beanies.size(), 2u);
  EXPECT_DOUBLE_EQ(s.beanie().beanies[0].m, 2.0);
  EXPECT_DOUBLE_EQ(s.beanie().beanies[0].B, 0.5);
  EXPECT_DOUBLE_EQ(s.beanie().beanies[0].C, 0.75);
  EXPECT_DOUBLE_EQ(s.beanie().beanies[0].a, 0.3);
  EXPECT_DOUBLE_EQ(s.beanie().beanies[0].k, 4.0);
  EXPECT_DOUBLE_EQ(s.beanie().beanies[1].m, 1.5);
  EXPECT_DOUBLE_EQ(s.beanie().beanies[1].B, sim::BeanieParams{}.B);  // default kept
  EXPECT_DOUBLE_EQ(s.beanie().starts[1].x, 1.0);
  EXPECT_DOUBLE_EQ(s.beanie().starts[1].y, -2.0);
  EXPECT_DOUBLE_EQ(s.beanie().starts[1].theta, 0.5);
  EXPECT_DOUBLE_EQ(s.beanie().starts[1].phid, 3.0);

  // colours from hex and from arrays, labels per beanie
  ASSERT_EQ(s.view.palette.size(), 2u);
  EXPECT_FLOAT_EQ(s.view.palette[0].r, 1.0f);
  EXPECT_FLOAT_EQ(s.view.palette[0].g, 0.0f);
  EXPECT_NEAR(s.view.palette[0].a, 128 / 255.0f, 1e-6);
  EXPECT_FLOAT_EQ(s.view.palette[1].g, 0.5f);
  EXPECT_FLOAT_EQ(s.view.palette[1].a, 1.0f);
  ASSERT_EQ(s.view.labels.size(), 2u);
  EXPECT_EQ(s.view.labels[0], "left");
  EXPECT_EQ(s.view.labels[1], "");

  // integrator, render and view settings
  EXPECT_DOUBLE_EQ(s.simulate.t_end, 12.5);
  EXPECT_DOUBLE_EQ(s.simulate.integrator().rtol, 1e-6);
  EXPECT_EQ(s.render.width, 640);
  EXPECT_EQ(s.render.height, 360);
  EXPECT_DOUBLE_EQ(s.render.fps, 24.0);
  ASSERT_TRUE(s.render.at.has_value());
  EXPECT_DOUBLE_EQ(*s.render.at, 3.0);
  EXPECT_EQ(s.render.crf, 28);
  EXPECT_EQ(s.render.preset, "medium");
  EXPECT_EQ(s.render.msaa, 4);
  EXPECT_EQ(s.render.png, scene::PngLevel::Small);
  EXPECT_EQ(s.view.frame, "platform");
  EXPECT_EQ(s.view.camera.mode, scene::CameraMode::Fixed);
  EXPECT_DOUBLE_EQ(s.view.camera.center_x, 1.5);
  EXPECT_DOUBLE_EQ(s.view.camera.center_y, -0.5);
  EXPECT_DOUBLE_EQ(s.view.camera.span, 8.0);
  EXPECT_TRUE(s.view.layers.listed);
  EXPECT_TRUE(s.view.layers.has("platform"));
  EXPECT_TRUE(s.view.layers.has("beanie"));
  EXPECT_FALSE(s.view.layers.has("trail"));
  EXPECT_EQ(s.view.layers.on.size(), 2u);
  EXPECT_EQ(s.view.ghosts, 3);
  EXPECT_FALSE(s.view.overlay);
  EXPECT_FLOAT_EQ(s.view.background.r, 0.0f);
}

// a minimal file gets the documented defaults
TEST_F(SceneLoadTest, MissingSectionsTakeDefaults) {
  const SceneSpec s = loadScene(write("min.toml", "[scene]\n[[beanie]]\n"));
  const SceneSpec d;
  EXPECT_EQ(s.system, "beanie");
  EXPECT_EQ(s.title, "");
  EXPECT_DOUBLE_EQ(s.simulate.t_end, d.simulate.t_end);
  EXPECT_DOUBLE_EQ(s.simulate.rtol, d.simulate.rtol);
  EXPECT_EQ(s.render.width, d.render.width);
  EXPECT_EQ(s.render.preset, d.render.preset);
  EXPECT_FALSE(s.render.at.has_value());
  EXPECT_EQ(s.beanie().platform.drive, sim::PlatformDrive::Free);
  EXPECT_EQ(s.beanie().platform.target, 0);
  EXPECT_DOUBLE_EQ(s.beanie().beanies.at(0).m, sim::BeanieParams{}.m);
}

// the vortex system reads its own sections; the body mass defaults to pi R^2
TEST_F(SceneLoadTest, VortexScene) {
  const SceneSpec s = loadScene(write("v.toml", R"(
[scene]
system = "vortex"
[body]
R = 2
u = 0.5
[[vortex]]
x = 3
y = 1
kappa = -0.5
[[vortex]]
x = -4
[ejection]
controller = "schedule"
schedule = [{t = 1, gamma = 0.5, alpha = 0.1}, {t = 2, gamma = -0.5}]
[view]
layers = ["flow", "vortices"]
)"));
  EXPECT_EQ(s.system, "vortex");
  EXPECT_DOUBLE_EQ(s.vortex().body.R, 2.0);
  EXPECT_NEAR(s.vortex().body.m, M_PI * 4, 1e-12);
  EXPECT_DOUBLE_EQ(s.vortex().body.u, 0.5);
  ASSERT_EQ(s.vortex().vortices.size(), 2u);
  EXPECT_DOUBLE_EQ(s.vortex().vortices[0].kappa, -0.5);
  EXPECT_DOUBLE_EQ(s.vortex().vortices[1].x, -4.0);
  EXPECT_DOUBLE_EQ(s.vortex().vortices[1].kappa, 1.0);
  EXPECT_EQ(s.vortex().ejection.controller, sim::EjectionController::Schedule);
  ASSERT_EQ(s.vortex().ejection.schedule.size(), 2u);
  EXPECT_DOUBLE_EQ(s.vortex().ejection.schedule[1].t, 2.0);
  EXPECT_DOUBLE_EQ(s.vortex().ejection.schedule[1].gamma, -0.5);
  EXPECT_THROW(s.beanie(), std::bad_any_cast);  // the model is the vortex system's
}

// linspace includes both ends; the parameter keeps its location for later errors
TEST_F(SceneLoadTest, SweepLinspace) {
  const std::string path = write("sweep.toml", R"([scene]
[[beanie]]
[sweep]
parameter = "platform.omega"
linspace = [0.5, 2.5, 5]
)");
  const SceneSpec s = loadScene(path);
  ASSERT_TRUE(s.sweep.present);
  EXPECT_EQ(s.sweep.parameter, "platform.omega");
  ASSERT_EQ(s.sweep.values.size(), 5u);
  EXPECT_DOUBLE_EQ(s.sweep.values.front(), 0.5);
  EXPECT_DOUBLE_EQ(s.sweep.values[1], 1.0);
  EXPECT_DOUBLE_EQ(s.sweep.values.back(), 2.5);
  EXPECT_EQ(s.sweep.parameter_where, path + ":4:1");
}

// --set replaces numbers, and [[beanie]] entries are numbered from 1
TEST_F(SceneLoadTest, SetOverridesNumbersAndBeanieByIndex) {
  const std::string path = write("two.toml", kTwoBeanies);
  const SceneSpec s = loadScene(path, {"platform.M=2.5", "beanie.1.phi=0.8", "beanie.2.m=7"});
  EXPECT_DOUBLE_EQ(s.beanie().platform.M, 2.5);
  EXPECT_DOUBLE_EQ(s.beanie().starts[0].phi, 0.8);
  EXPECT_DOUBLE_EQ(s.beanie().beanies[1].m, 7.0);
  // the untouched values stay as in the file
  EXPECT_DOUBLE_EQ(s.beanie().beanies[0].m, 2.0);
  EXPECT_DOUBLE_EQ(s.beanie().starts[1].phi, 0.0);
  EXPECT_EQ(s.overrides.size(), 3u);
  EXPECT_EQ(s.overrides[1], "beanie.1.phi=0.8");
}

// strings (quoted or bare), booleans, arrays and integers-as-numbers
TEST_F(SceneLoadTest, SetOverridesOtherTypes) {
  const std::string path = write("two.toml", kTwoBeanies);
  const SceneSpec s = loadScene(path, {"render.preset=\"slow\"", "platform.drive=holonomic",
                                       "view.overlay=true", "view.center=[4, 5.5]",
                                       "view.layers=[\"trail\"]", "simulate.t_end=3",
                                       "beanie.2.label=right"});
  EXPECT_EQ(s.render.preset, "slow");
  EXPECT_EQ(s.beanie().platform.drive, sim::PlatformDrive::Holonomic);
  EXPECT_TRUE(s.view.overlay);
  EXPECT_DOUBLE_EQ(s.view.camera.center_x, 4.0);
  EXPECT_DOUBLE_EQ(s.view.camera.center_y, 5.5);
  EXPECT_TRUE(s.view.layers.has("trail"));
  EXPECT_EQ(s.view.layers.on.size(), 1u);
  EXPECT_DOUBLE_EQ(s.simulate.t_end, 3.0);
  EXPECT_EQ(s.view.labels.at(1), "right");
}

// --set may add a key or a whole section that the file does not have
TEST_F(SceneLoadTest, SetAddsMissingKeysAndSections) {
  const SceneSpec s = loadScene(write("min.toml", "[scene]\n[[beanie]]\n"),
                                {"simulate.t_end=2", "render.width=321"});
  EXPECT_DOUBLE_EQ(s.simulate.t_end, 2.0);
  EXPECT_EQ(s.render.width, 321);
}

// later overrides of the same key win
TEST_F(SceneLoadTest, LaterSetWins) {
  const SceneSpec s = loadScene(write("two.toml", kTwoBeanies), {"platform.M=2", "platform.M=9"});
  EXPECT_DOUBLE_EQ(s.beanie().platform.M, 9.0);
}

// one parsed document serves many specs (sweeps); overrides never leak into the next one
TEST_F(SceneLoadTest, DocumentIsReusable) {
  const SceneDocument doc(write("two.toml", kTwoBeanies));
  const SceneSpec a = doc.spec({"platform.omega=5"});
  const SceneSpec b = doc.spec();
  EXPECT_DOUBLE_EQ(a.beanie().platform.omega, 5.0);
  EXPECT_DOUBLE_EQ(b.beanie().platform.omega, 2.0);
  EXPECT_EQ(doc.path(), (dir_ / "two.toml").string());
  EXPECT_EQ(b.path, doc.path());
}
