// The scene key table (scene_keys.h) is the validator's: every reader checks its keys, types,
// defaults and limits against it, and docs/scenes.md is printed from it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "scene/load_scene.h"
#include "scene/scene_keys.h"
#include "temp_dir_test.h"

using namespace ambient::scene;
namespace fs = std::filesystem;

namespace {

class SceneKeysTest : public ambient::testing::TempDirTest {
 protected:
  std::string write(const std::string& text) const {
    const std::string path = file("scene.toml");
    std::ofstream(path) << text;
    return path;
  }
};

// every beanie-side section once (with a [sweep], a [figure] and a panel)
const char* kAllBeanieSections = R"(
[scene]
system = "beanie"
[simulate]
t_end = 5
[render]
width = 64
[view]
trail = 1
[platform]
M = 2
[[beanie]]
m = 1
[sweep]
parameter = "platform.omega"
values = [1.0, 1.2]
[figure]
[[figure.panel]]
kind = "sweep"
)";

// every vortex-side section once, with a schedule
const char* kAllVortexSections = R"(
[scene]
system = "vortex"
[body]
R = 1
[[vortex]]
x = 3
kappa = 0.5
[ejection]
controller = "schedule"
schedule = [{t = 1, gamma = 0.5, alpha = 0}]
[neighbour]
x = -5
)";

}  // namespace

TEST(SceneKeys, EveryExampleSceneLoadsAgainstTheTable) {
  // a disagreement would throw std::logic_error instead of loading
  int scenes = 0;
  for (const auto& e : fs::directory_iterator(fs::path(AMBIENT_SOURCE_DIR) / "scenes")) {
    if (e.path().extension() != ".toml") continue;
    EXPECT_NO_THROW(loadScene(e.path().string())) << e.path();
    ++scenes;
  }
  EXPECT_GE(scenes, 10);
}

TEST_F(SceneKeysTest, EverySectionOfTheTableIsReadAndChecked) {
  EXPECT_NO_THROW(loadScene(write(kAllBeanieSections)));
  EXPECT_NO_THROW(loadScene(write(kAllVortexSections)));
}

TEST(SceneKeys, AReaderThatDiffersFromTheTableIsCaught) {
  // [platform] M is a number, default 1, > 0
  EXPECT_NO_THROW(checkKeyUse("platform", "M",
                              {.type = KeyType::Number, .number = 1.0, .range = Range::Positive}));
  EXPECT_THROW(checkKeyUse("platform", "M",
                           {.type = KeyType::Number, .number = 2.0, .range = Range::Positive}),
               std::logic_error);
  EXPECT_THROW(checkKeyUse("platform", "M", {.type = KeyType::Number, .number = 1.0,
                                             .range = Range::NonNegative}),
               std::logic_error);
  EXPECT_THROW(checkKeyUse("platform", "M", {.type = KeyType::Integer, .number = 1.0}),
               std::logic_error);
  EXPECT_THROW(checkKeyUse("platform", "mass", {.type = KeyType::Number, .number = 1.0}),
               std::logic_error);
  // [[beanie]] 3 is the table's "beanie"; integer limits and choices are compared too
  EXPECT_NO_THROW(checkKeyUse("beanie.3", "k", {.type = KeyType::Number, .number = 1.0,
                                                .range = Range::NonNegative, .max = 1e6}));
  // and its bound
  EXPECT_THROW(checkKeyUse("beanie.3", "k", {.type = KeyType::Number, .number = 1.0,
                                             .range = Range::NonNegative}),
               std::logic_error);
  EXPECT_THROW(checkKeyUse("render", "crf",
                           {.type = KeyType::Integer, .number = 20.0, .lo = 0, .hi = 63}),
               std::logic_error);
  const std::vector<std::string> fewer = {"world", "platform"};
  EXPECT_THROW(checkKeyUse("view", "frame",
                           {.type = KeyType::Choice, .text = "world", .choices = &fewer}),
               std::logic_error);
  // a section must ask for exactly the table's keys
  EXPECT_THROW(checkSectionKeys("scene", {"title", "system"}), std::logic_error);
  EXPECT_NO_THROW(checkSectionKeys("scene", {"title", "description", "system"}));
  EXPECT_THROW(checkSectionKeys("scene", {"title", "description", "system", "extra"}),
               std::logic_error);
}

TEST(SceneKeys, MarkdownHasEverySectionAndOneRowPerKey) {
  const std::string md = sceneKeysMarkdown();
  for (const SectionInfo& s : sceneSections())
    EXPECT_NE(md.find("## `" + std::string(s.heading) + "`"), std::string::npos) << s.heading;
  size_t rows = 0;
  for (size_t at = md.find("\n| `"); at != std::string::npos; at = md.find("\n| `", at + 1)) ++rows;
  EXPECT_EQ(rows, sceneKeys().size());
}
