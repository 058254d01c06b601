// The session's core without ImGui or GL: edits and their refusals, seeking the playhead,
// the sweep, perturbations recorded as events, reload of the scene file, export requests.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core_driver.h"
#include "scene/load_scene.h"
#include "temp_dir_test.h"

namespace ambient::viewer {
namespace {

using namespace testing;

// tests that write files, each in a fresh directory
class SessionCoreFiles : public ambient::testing::TempDirTest {};

TEST(SessionCore, AnEditRestartsTheRunAndARefusalKeepsTheScene) {
  SessionCore c(options("beanie_passive.toml"));
  ASSERT_TRUE(c.waitForSimulation(60));
  const long gen = c.generation();
  const double t_end = c.spec().simulate.t_end;
  EXPECT_FALSE(c.edit("simulate.t_end", "5.0"));
  EXPECT_GT(c.generation(), gen);
  EXPECT_DOUBLE_EQ(c.spec().simulate.t_end, 5.0);
  ASSERT_TRUE(c.waitForSimulation(60));
  EXPECT_NEAR(c.status().simulated_t, 5.0, 1e-9);
  // a value the validator refuses: its message, kept by key; nothing else changed
  const long taken = c.generation();
  const auto refused = c.edit("simulate.t_end", "-1.0");
  ASSERT_TRUE(refused);
  EXPECT_EQ(c.refusals().at("simulate.t_end"), *refused);
  EXPECT_EQ(c.generation(), taken);
  EXPECT_DOUBLE_EQ(c.spec().simulate.t_end, 5.0);
  // undone: the scene's own value again
  EXPECT_FALSE(c.unedit("simulate.t_end"));
  EXPECT_DOUBLE_EQ(c.spec().simulate.t_end, t_end);
  EXPECT_EQ(c.refusals().count("simulate.t_end"), 0u);
}

TEST(SessionCore, SeekingShowsTheSampleAtThePlayheadBackAndForth) {
  SessionCore c(options("beanie_passive.toml"));
  ASSERT_TRUE(c.waitForSimulation(60));
  const double dt = c.playback().timeline().sampleInterval();
  for (double t : {10.0, 2.5, 20.0, 0.0}) {
    c.playback().seek(t);
    const auto frame = c.pictureFrame(640, 360);
    ASSERT_TRUE(frame) << t;
    EXPECT_EQ(frame->width, 640);
    EXPECT_NEAR(shownTime(c), t, dt) << t;
  }
  // the camera is the frame's main panel's
  ASSERT_TRUE(c.camera());
  EXPECT_GT(c.camera()->span, 0);
}

TEST(SessionCore, ASweepValueLoadsItsRun) {
  SessionCore c(options("fig3_5_frequency_response.toml",
                            {"sweep.linspace=[0.6, 1.4, 5]", "sweep.T=100.0", "simulate.t_end=20.0"}));
  ASSERT_TRUE(c.hasSweep());
  ASSERT_EQ(c.spec().sweep.values.size(), 5u);
  const long gen = c.generation();
  EXPECT_FALSE(c.loadSweepValue(3));
  EXPECT_GT(c.generation(), gen);
  ASSERT_TRUE(c.sweptValue());
  EXPECT_DOUBLE_EQ(*c.sweptValue(), c.spec().sweep.values[3]);
  EXPECT_TRUE(c.loadSweepValue(99));  // no such value: refused
}

TEST(SessionCore, AnEjectionIsRecordedAsAnEventAndCleared) {
  SessionCore c(options("fig5_4_impact_flow.toml", {"simulate.t_end=6"}));
  ASSERT_TRUE(c.waitForSimulation(60));
  c.playback().seek(2);
  const long gen = c.generation();
  // E: one event at the playhead, the run simulated again with it
  EXPECT_TRUE(c.shortcut(Key::E));
  ASSERT_EQ(c.recordedEvents().size(), 1u);
  EXPECT_GT(c.generation(), gen);
  // saved as an [[event]] table at the end, the header counting it
  const std::string text = c.sceneText();
  EXPECT_NE(text.find("\n[[event]]\nkind = "), std::string::npos) << text;
  EXPECT_NE(text.find("(and 1 [[event]] tables added at the end)"), std::string::npos) << text;
  ASSERT_TRUE(c.waitForSimulation(60));
  EXPECT_EQ(c.status().error, "");
  c.clearEvents();
  EXPECT_TRUE(c.recordedEvents().empty());
  EXPECT_EQ(c.message(), "perturbations cleared");
  // an event the scene refuses: its message, nothing recorded
  EXPECT_TRUE(c.recordEvent("{ t = -5, kind = \"nonsense\" }"));
  EXPECT_TRUE(c.recordedEvents().empty());
}

TEST(SessionCore, ADragOnABodyInPerturbModeRecordsASpringForce) {
  SessionCore c(options("beanie_passive.toml"));
  ASSERT_TRUE(c.waitForSimulation(60));
  c.playback().seek(5);
  ASSERT_TRUE(c.pictureFrame(640, 360));
  const std::vector<study::GrabTarget> targets = c.grabTargets();
  ASSERT_FALSE(targets.empty());
  const auto at = c.pixelOf(targets[0].x, targets[0].y);
  ASSERT_TRUE(at);
  EXPECT_TRUE(c.shortcut(Key::P));
  c.pointer(MouseMove{(*at)[0], (*at)[1]}, false);
  c.pointer(MouseButton{0, true}, false);
  ASSERT_TRUE(c.drag());
  c.pointer(MouseMove{(*at)[0] + 60, (*at)[1]}, false);
  c.pointer(MouseButton{0, false}, false);
  EXPECT_FALSE(c.drag());
  ASSERT_EQ(c.recordedEvents().size(), 1u);
  EXPECT_NE(c.message().find("recorded a pull"), std::string::npos);
}

TEST_F(SessionCoreFiles, AChangedSceneFileIsReloadedAndABrokenOneKeepsTheLastGoodScene) {
  const std::filesystem::path scene = file("scene.toml");
  std::filesystem::copy_file(scenePath("beanie_passive.toml"), scene);
  SessionOptions o = options("beanie_passive.toml", {"simulate.t_end=4.0"});
  o.scene = scene.string();
  SessionCore c(o);
  const std::string title = c.spec().title;
  // a new title, written with a later time stamp
  std::stringstream text;
  text << std::ifstream(scene).rdbuf();
  std::string s = text.str();
  const size_t at = s.find("title = \"");
  ASSERT_NE(at, std::string::npos);
  s.insert(at + 9, "Reloaded ");
  std::ofstream(scene) << s;
  std::filesystem::last_write_time(scene, std::filesystem::last_write_time(scene) + std::chrono::seconds(2));
  EXPECT_TRUE(c.reloadIfChanged());
  EXPECT_EQ(c.spec().title, "Reloaded " + title);
  EXPECT_DOUBLE_EQ(c.spec().simulate.t_end, 4.0);  // the edits stay
  EXPECT_EQ(c.reloadError(), "");
  // a broken file: the last good scene, and why
  std::ofstream(scene) << "[scene\n";
  std::filesystem::last_write_time(scene, std::filesystem::last_write_time(scene) + std::chrono::seconds(4));
  EXPECT_TRUE(c.reloadIfChanged());
  EXPECT_NE(c.reloadError(), "");
  EXPECT_EQ(c.spec().title, "Reloaded " + title);
  EXPECT_FALSE(c.reloadIfChanged());  // unchanged since
}

TEST_F(SessionCoreFiles, ExportRequestsNameTheirFilesAndTheSceneIsWrittenAtOnce) {
  const std::filesystem::path dir = file("");
  SessionOptions o = options("beanie_passive.toml", {"simulate.t_end=4.0"});
  o.export_dir = dir.string();
  SessionCore c(o);
  std::snprintf(c.exportStem().data(), c.exportStem().size(), "%s", "../../out");
  c.playback().seek(2);
  // PNG and MP4 wait for the view, in the export directory whatever the stem says
  c.requestExport(ExportKind::Png);
  c.requestExport(ExportKind::Video);
  const std::vector<ExportRequest> asked = c.takeExportRequests();
  ASSERT_EQ(asked.size(), 2u);
  EXPECT_EQ(asked[0].kind, ExportKind::Png);
  EXPECT_EQ(asked[0].path, (dir / "out.png").string());
  EXPECT_EQ(asked[1].path, (dir / "out.mp4").string());
  EXPECT_TRUE(c.takeExportRequests().empty());
  // the scene: written now, with the edits and the playhead
  c.requestExport(ExportKind::Scene);
  const std::filesystem::path saved = dir / "out.toml";
  ASSERT_TRUE(std::filesystem::exists(saved));
  EXPECT_EQ(c.message(), "wrote " + saved.string());
  const scene::SceneSpec spec = scene::loadScene(saved.string(), {}, scene::SpecUse::Frames);
  EXPECT_DOUBLE_EQ(spec.simulate.t_end, 4.0);
  ASSERT_TRUE(spec.render.at);
  EXPECT_DOUBLE_EQ(*spec.render.at, c.playback().time());
}

}  // namespace
}  // namespace ambient::viewer
