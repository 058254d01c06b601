// [[event]] is validated like every other section: each wrong value is refused with a message
// naming the event and the key; events are appended from the command line with name+={...}.
#include <gtest/gtest.h>

#include <string>

#include "scene/load_scene.h"

namespace ambient {
namespace {

const std::string kBeanie = "[scene]\nsystem = \"beanie\"\n[simulate]\nt_end = 10.0\n[[beanie]]\n[[beanie]]\n";
const std::string kVortex = "[scene]\nsystem = \"vortex\"\n[simulate]\nt_end = 10.0\n";

scene::SceneSpec load(const std::string& text, const std::vector<std::string>& sets = {}) {
  return scene::SceneDocument::fromText("events.toml", text).spec(sets);
}

// the message of the refusal, "" when the scene loads
std::string refusal(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    load(text, sets);
  } catch (const scene::SceneError& e) {
    return e.what();
  }
  return "";
}

void expectRefused(const std::string& text, std::initializer_list<const char*> words,
                   const std::vector<std::string>& sets = {}) {
  const std::string m = refusal(text, sets);
  ASSERT_FALSE(m.empty()) << "accepted:\n" << text;
  for (const char* w : words) EXPECT_NE(m.find(w), std::string::npos) << "'" << w << "' not in: " << m;
}

TEST(EventScene, ReadsEveryKindIntoItsModel) {
  const scene::SceneSpec b = load(kBeanie +
                                  "[[event]]\nkind = \"force\"\nt = 1\nduration = 2\nfx = 3\nfy = -4\n"
                                  "[[event]]\nkind = \"force\"\ntarget = \"beanie\"\nbeanie = 2\nt = 0\nduration = 0.5\nfy = 1\n");
  ASSERT_EQ(b.beanie().forces.size(), 2u);
  EXPECT_EQ(b.beanie().forces[0].beanie, -1);
  EXPECT_EQ(b.beanie().forces[0].fx, 3);
  EXPECT_EQ(b.beanie().forces[0].fy, -4);
  EXPECT_EQ(b.beanie().forces[0].duration, 2);
  EXPECT_EQ(b.beanie().forces[1].beanie, 1);
  const scene::SceneSpec v = load(kVortex + "[[event]]\nkind = \"vortex\"\nt = 2\nx = 3\ny = -1\ngamma = -0.5\n"
                                            "[[event]]\nkind = \"ejection\"\nt = 4\ngamma = 0.3\nalpha = 1\n");
  ASSERT_EQ(v.vortex().drops.size(), 1u);
  EXPECT_EQ(v.vortex().drops[0].gamma, -0.5);
  EXPECT_EQ(v.vortex().drops[0].x, 3);
  ASSERT_EQ(v.vortex().manual_ejections.size(), 1u);
  EXPECT_EQ(v.vortex().manual_ejections[0].alpha, 1);
}

TEST(EventScene, RefusesTimesOutsideTheRun) {
  expectRefused(kVortex + "[[event]]\nkind = \"vortex\"\nt = 10.5\nx = 3\n", {"[[event]] 1", "t = 10.5 s", "after the end", "t_end = 10 s"});
  expectRefused(kBeanie + "[[event]]\nkind = \"force\"\nt = 9\nduration = 2\nfx = 1\n", {"[[event]] 1", "until 11 s"});
  expectRefused(kVortex + "[[event]]\nkind = \"ejection\"\nt = -1\n", {"[[event]] 1", "'t'"});
  expectRefused(kBeanie + "[[event]]\nkind = \"force\"\nt = 1\nduration = 0\n", {"'duration'"});
  // a shorter run given on the command line refuses the event it no longer holds
  expectRefused(kVortex + "[[event]]\nkind = \"vortex\"\nt = 5\nx = 3\n", {"after the end"}, {"simulate.t_end=4"});
}

TEST(EventScene, RefusesAKindThatDoesNotFitTheSystemNamingTheEventAndKey) {
  expectRefused(kBeanie + "[[event]]\nkind = \"force\"\nt = 1\nduration = 1\n[[event]]\nkind = \"vortex\"\nt = 1\n",
                {"[[event]] 2", "kind = \"vortex\"", "beanie scene", "force"});
  expectRefused(kVortex + "[[event]]\nkind = \"force\"\nt = 1\nduration = 1\n", {"[[event]] 1", "vortex scene"});
  expectRefused(kVortex + "[[event]]\nkind = \"jolt\"\nt = 1\n", {"'kind'", "[[event]] 1", "'force', 'vortex', 'ejection'"});
  expectRefused(kVortex + "[[event]]\nt = 1\n", {"[[event]] 1", "needs kind"});
}

TEST(EventScene, RefusesKeysOfAnotherKindAndBadValues) {
  expectRefused(kVortex + "[[event]]\nkind = \"vortex\"\nt = 1\nx = 3\nduration = 2\n",
                {"[[event]] 1", "'duration' is not a key of kind = \"vortex\""});
  expectRefused(kBeanie + "[[event]]\nkind = \"force\"\nt = 1\nduration = 1\ntarget = \"beanie\"\nbeanie = 3\n", {"'beanie'"});
  expectRefused(kBeanie + "[[event]]\nkind = \"force\"\nt = 1\nduration = 1\nbeanie = 1\n", {"target = \"beanie\""});
  expectRefused(kBeanie + "[[event]]\nkind = \"force\"\nt = 1\nduration = 1\nfx = \"strong\"\n", {"'fx'", "number"});
  expectRefused(kBeanie + "[[event]]\nkind = \"force\"\nt = 1\nduration = 1\nfx = nan\n", {"'fx'", "finite"});
  expectRefused(kBeanie + "[[event]]\nkind = \"force\"\nt = 1\nduration = 1\nfz = 1\n", {"fz"});
  // a driven platform's motion is prescribed: no force on it
  expectRefused(kBeanie + "[platform]\ndrive = \"servo\"\n[[event]]\nkind = \"force\"\nt = 1\nduration = 1\nfx = 1\n",
                {"[[event]] 1", "drive"});
}

TEST(EventScene, AppendsEventsFromTheCommandLine) {
  const scene::SceneSpec s = load(kVortex, {"event+={kind = \"vortex\", t = 2, x = 3, gamma = 0.25}",
                                            "event+={kind = \"ejection\", t = 3}"});
  ASSERT_EQ(s.vortex().drops.size(), 1u);
  EXPECT_EQ(s.vortex().drops[0].gamma, 0.25);
  EXPECT_EQ(s.vortex().manual_ejections.size(), 1u);
  // a bad appended event is located at its option
  expectRefused(kVortex, {"--set event+=", "after the end"}, {"event+={kind = \"vortex\", t = 20}"});
  expectRefused(kVortex, {"inline table"}, {"event+=3"});
  expectRefused(kVortex, {"top-level"}, {"ejection.x+={t = 1}"});
  // and the document's text holds them, loading to the same events
  const std::string text = scene::SceneDocument::fromText("e.toml", kVortex).text({"event+={kind = \"vortex\", t = 2, x = 3}"});
  EXPECT_EQ(load(text).vortex().drops.size(), 1u);
}

}  // namespace
}  // namespace ambient
