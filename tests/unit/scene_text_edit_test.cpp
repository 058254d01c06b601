// Saving a scene edits the user's own text (scene/scene_text_edit.h): with no override every
// scene comes back byte for byte; an edited value is replaced in place with its comment kept; a
// new key lands in its section, a new section at the end; events become [[event]] tables;
// numbers read shortest; and whatever the edits, the text means what the overrides mean.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <toml++/toml.h>

#include "scene/load_scene.h"
#include "scene/scene_text_edit.h"

namespace {

using ambient::scene::editSceneText;
using ambient::scene::SceneDocument;

std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(SceneTextEdit, EveryExampleSceneComesBackUnchanged) {
  int scenes = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(AMBIENT_SOURCE_DIR) + "/scenes")) {
    if (e.path().extension() != ".toml") continue;
    const SceneDocument doc(e.path().string());
    EXPECT_EQ(doc.text({}), readFile(e.path())) << e.path();
    ++scenes;
  }
  EXPECT_GE(scenes, 17);
}

const char* kScene = R"(# my scene
[scene]
title = "test"   # shown in the overlay
system = "beanie"

[platform]
M = 1.0            # platform mass, kg
drive = "free"

# the one beanie
[[beanie]]
m = 1.0
phi = 1.0          # wound up

[simulate]
t_end = 10.0
)";

TEST(SceneTextEdit, ValuesAreReplacedInPlaceWithTheirComments) {
  const auto out = editSceneText(kScene, {"platform.M=2.5", "beanie.1.phi=0.10000000000000001"});
  ASSERT_TRUE(out);
  EXPECT_NE(out->find("M = 2.5            # platform mass, kg\n"), std::string::npos) << *out;
  EXPECT_NE(out->find("phi = 0.1          # wound up\n"), std::string::npos) << *out;
  EXPECT_NE(out->find("# my scene\n[scene]\n"), std::string::npos);
  EXPECT_NE(out->find("# the one beanie\n[[beanie]]"), std::string::npos);
}

TEST(SceneTextEdit, NewKeysGoIntoTheirSectionAndNewSectionsAtTheEnd) {
  const auto out = editSceneText(kScene, {"platform.omega=1.2", "render.at=11.25"});
  ASSERT_TRUE(out);
  EXPECT_NE(out->find("drive = \"free\"\nomega = 1.2\n\n# the one beanie"), std::string::npos) << *out;
  EXPECT_NE(out->find("t_end = 10.0\n\n[render]\nat = 11.25\n"), std::string::npos) << *out;
}

TEST(SceneTextEdit, EventsBecomeTablesAtTheEnd) {
  const auto out = editSceneText(kScene, {"event+={kind = \"force\", t = 1.5, fx = 0.30000000000000004, target = 1}"});
  ASSERT_TRUE(out);
  EXPECT_NE(out->find("\n[[event]]\nkind = \"force\"\nt = 1.5\nfx = 0.30000000000000004\ntarget = 1\n"), std::string::npos)
      << *out;
}

// what the edited text means: the document with the overrides applied, for a mix of edits on
// every example scene (SceneDocument::text checks this and falls back to a re-serialized file
// when it would not hold; here it must hold without the fallback)
TEST(SceneTextEdit, TheEditedTextMeansTheOverrides) {
  const std::vector<std::string> sets = {"simulate.t_end=3.5", "render.at=1.2345678901234567", "view.trail=2"};
  for (const char* name : {"beanie_passive", "fig4_2_entrainment", "fig5_4_impact_flow", "fig3_5_frequency_response"}) {
    const std::string path = std::string(AMBIENT_SOURCE_DIR) + "/scenes/" + name + ".toml";
    const auto out = editSceneText(readFile(path), sets);
    ASSERT_TRUE(out) << name;
    const SceneDocument edited = SceneDocument::fromText(path, *out);
    const SceneDocument original(path);
    EXPECT_EQ(edited.text({}), *out) << name;                  // it loads, and reads back as written
    EXPECT_EQ(toml::parse(*out), toml::parse(original.text(sets))) << name;
    EXPECT_EQ(edited.spec({}).simulate.t_end, 3.5) << name;
    EXPECT_EQ(*edited.spec({}).render.at, 1.2345678901234567) << name;
  }
}

TEST(SceneTextEdit, FloatsReadShortest) {
  EXPECT_EQ(ambient::scene::tidyValue("1.0000000000000001e-09"), "1e-09");
  EXPECT_EQ(ambient::scene::tidyValue("0.10000000000000001"), "0.1");
  EXPECT_EQ(ambient::scene::tidyValue("2.0"), "2.0");
  EXPECT_EQ(ambient::scene::tidyValue("2"), "2");             // an integer stays one
  EXPECT_EQ(ambient::scene::tidyValue("\"1.50\""), "\"1.50\"");  // a string is kept
}

}  // namespace
