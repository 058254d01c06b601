// No edit ends a session: extreme values are refused by the validator, any other exception on
// the way (a reader, a picture, the model on the simulation thread) is refused or fails the
// run, the scene stays as it was, and the refusals kept stay few however many keys are tried.
#include <gtest/gtest.h>

#include <stdexcept>

#include "session_driver.h"
#include "study/spring_system.h"

namespace ambient::viewer {
namespace {

using namespace testing;

// the edits an attacker of `ambient serve` sent (issue 21); each ended the session
TEST(SessionRefusals, ExtremeValuesAreRefusedAndTheSessionGoesOn) {
  Session s(options("beanie_passive.toml"));
  frames(s, 2);
  const long gen = s.generation();
  for (const auto& [key, value] : {std::pair{"simulate.t_end", "2e38"}, {"render.scale", "1e39"},
                                   {"view.span", "1e300"}, {"beanie.1.x", "-1e39"}}) {
    const std::optional<std::string> refused = s.edit(key, value);
    ASSERT_TRUE(refused) << key << " = " << value;
    EXPECT_NE(refused->find(std::string(key).substr(std::string(key).rfind('.') + 1)), std::string::npos) << *refused;
    EXPECT_EQ(s.refusals().at(key), *refused);
    frames(s, 2);
  }
  EXPECT_EQ(s.generation(), gen);
  EXPECT_EQ(s.spec().simulate.t_end, 30);
  EXPECT_EQ(s.spec().render.scale, 1);
  // the valid one is taken (it was a std::logic_error of the key table)
  EXPECT_EQ(s.edit("platform.size", "[1, 1]"), std::nullopt);
  EXPECT_EQ(s.spec().view.plate_w, 1);
  frames(s, 2);
}

TEST(SessionRefusals, TenThousandRefusedKeysKeepTheNewestFew) {
  Session s(options("beanie_passive.toml"));
  for (int i = 0; i < 10000; ++i) ASSERT_TRUE(s.edit("platform.no_such_key_" + std::to_string(i), "1"));
  EXPECT_EQ(s.refusals().size(), Refusals::kMaxKeys);
  EXPECT_EQ(s.refusals().count("platform.no_such_key_9999"), 1u);
  EXPECT_EQ(s.refusals().count("platform.no_such_key_0"), 0u);
  // a key refused again is the newest: it stays while 31 others come
  ASSERT_TRUE(s.edit("beanie.1.m", "-1"));
  for (int i = 0; i < int(Refusals::kMaxKeys) - 1; ++i) s.edit("view.no_such_key_" + std::to_string(i), "1");
  EXPECT_EQ(s.refusals().count("beanie.1.m"), 1u);
  // and an accepted edit clears its key's refusal
  EXPECT_EQ(s.edit("beanie.1.m", "2"), std::nullopt);
  EXPECT_EQ(s.refusals().count("beanie.1.m"), 0u);
  frames(s, 1);
}

// the spring system of tests/study with faults planted: its reader throws std::logic_error for
// x0 > 10, its animation std::runtime_error for x0 > 5, its sampler on the simulation thread for k > 100
class ThrowingSampler : public study::RunSampler {
 public:
  explicit ThrowingSampler(std::unique_ptr<study::RunSampler> inner) : inner_(std::move(inner)) {}
  const std::vector<std::string>& columns() const override { return inner_->columns(); }
  void sample(double t, std::vector<double>& row) override {
    if (t > 0.5) throw std::runtime_error("a sampler bug");
    inner_->sample(t, row);
  }

 private:
  std::unique_ptr<study::RunSampler> inner_;
};

SessionOptions faultySpring() {
  ambient::testing::registerSpringSystem();
  SessionOptions o = options("");
  o.scene = std::string(AMBIENT_SOURCE_DIR) + "/tests/study/spring.toml";
  study::SystemEntry e = study::systemOf(scene::loadScene(o.scene));
  const auto spring = [](const scene::SceneSpec& s) { return s.modelAs<ambient::testing::SpringSpec>(); };
  e.sections.read = [read = e.sections.read, spring](scene::Section& top, scene::SceneSpec& spec) {
    read(top, spec);
    if (spring(spec).x0 > 10) throw std::logic_error("a reader bug");
  };
  e.animation = [animation = e.animation, spring](const scene::SceneSpec& s, const study::Timeline& tl, int w, int h) {
    if (spring(s).x0 > 5) throw std::runtime_error("an animation bug");
    return animation(s, tl, w, h);
  };
  e.sampler = [sampler = e.sampler, spring](const scene::SceneSpec& s) -> std::unique_ptr<study::RunSampler> {
    if (spring(s).k > 100) return std::make_unique<ThrowingSampler>(sampler(s));
    return sampler(s);
  };
  study::registerSystem(e);
  return o;
}

TEST(SessionRefusals, AnyExceptionOfAnEditIsARefusalAndTheSceneStays) {
  Session s(faultySpring());
  ASSERT_TRUE(s.waitForSimulation(60));
  frames(s, 2);
  const long gen = s.generation();
  // the reader's std::logic_error, then the picture's std::runtime_error
  EXPECT_EQ(s.edit("spring.x0", "20"), std::optional<std::string>("a reader bug"));
  EXPECT_EQ(s.edit("spring.x0", "7"), std::optional<std::string>("an animation bug"));
  EXPECT_EQ(s.refusals().at("spring.x0"), "an animation bug");
  EXPECT_FALSE(s.edits().has("spring.x0"));
  EXPECT_EQ(s.spec().modelAs<ambient::testing::SpringSpec>().x0, 1.0);
  frames(s, 2);
  // an edit that is taken still works, and unedit goes back
  EXPECT_EQ(s.edit("spring.x0", "2"), std::nullopt);
  EXPECT_EQ(s.unedit("spring.x0"), std::nullopt);
  EXPECT_EQ(s.spec().modelAs<ambient::testing::SpringSpec>().x0, 1.0);
  EXPECT_GT(s.generation(), gen);
  frames(s, 2);
}

TEST(SessionRefusals, AModelThatThrowsOnTheSimulationThreadFailsTheRun) {
  Session s(faultySpring());
  ASSERT_EQ(s.edit("spring.k", "200"), std::nullopt);
  ASSERT_TRUE(s.waitForSimulation(60));
  EXPECT_EQ(s.status().error, "simulation failed: a sampler bug");
  frames(s, 2);
  EXPECT_EQ(s.edit("spring.k", "4"), std::nullopt);
  ASSERT_TRUE(s.waitForSimulation(60));
  EXPECT_EQ(s.status().error, "");
}

}  // namespace
}  // namespace ambient::viewer
