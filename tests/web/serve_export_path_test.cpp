// Exports of a served session stay in its output directory whatever the name field holds
// (viewer::Session::exportPath, the hook `ambient serve` gives the session its --out with).
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "viewer/session.h"

using ambient::viewer::Session;
using ambient::viewer::SessionOptions;

TEST(ServeExportPath, TheNameFieldNeverLeavesTheDirectory) {
  SessionOptions o;
  o.scene = std::string(AMBIENT_SOURCE_DIR) + "/scenes/beanie_passive.toml";
  o.playing = false;
  o.export_dir = "/srv/out";
  Session s(o);
  const auto pathFor = [&](const char* stem) {
    std::strncpy(s.exportStem().data(), stem, s.exportStem().size() - 1);
    return s.exportPath(".png");
  };
  EXPECT_EQ(pathFor("run1"), "/srv/out/run1.png");
  EXPECT_EQ(pathFor("../../etc/evil"), "/srv/out/evil.png");
  EXPECT_EQ(pathFor("/abs/path/x"), "/srv/out/x.png");
  EXPECT_EQ(pathFor("..hidden"), "/srv/out/hidden.png");
  EXPECT_EQ(pathFor(".."), "/srv/out/ambient_view.png");
  EXPECT_EQ(pathFor("dir/"), "/srv/out/ambient_view.png");
  // without an export directory (ambient view): the working directory, as before
  o.export_dir.clear();
  Session view(o);
  EXPECT_EQ(view.exportPath(".mp4"), "ambient_view.mp4");
}
