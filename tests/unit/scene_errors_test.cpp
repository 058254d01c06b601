// Bad scene files and bad --set options: each is a SceneError whose message names the file and
// line:col of the key (or the --set option), the key, and a suggestion for a near miss.
#include <gtest/gtest.h>

#include "temp_dir_test.h"
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "scene/load_scene.h"

namespace fs = std::filesystem;
using ambient::scene::loadScene;
using ambient::scene::SceneError;

namespace {

// `text` contains `part`, and the failure shows both
::testing::AssertionResult has(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << part << "' not in: " << text;
}

const char* kGood = R"([scene]
system = "beanie"

[platform]
M = 1.0
drive = "free"

[[beanie]]
m = 1.0
k = 1.0
phi = 1.0

[[beanie]]
m = 2.0

[simulate]
t_end = 10
rtol = 1e-8

[render]
preset = "veryfast"

[view]
layers = ["platform", "beanie"]
)";

// a fresh directory per test; bad() writes kGood with one line replaced and loads it
class SceneErrorsTest : public ambient::testing::TempDirTest {
 protected:

  // the message of the SceneError that loading `text` throws ("" and a failure if none)
  std::string error(const std::string& text, const std::vector<std::string>& sets = {},
                    ambient::scene::SpecUse use = ambient::scene::SpecUse::Data) {
    path_ = (dir_ / "bad.toml").string();
    std::ofstream(path_) << text;
    try {
      loadScene(path_, sets, use);
    } catch (const SceneError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no SceneError for:\n" << text;
    return "";
  }
  // kGood with the first occurrence of `line` replaced by `with`
  std::string bad(const std::string& line, const std::string& with) {
    std::string text = kGood;
    const size_t at = text.find(line);
    EXPECT_NE(at, std::string::npos) << line;
    text.replace(at, line.size(), with);
    text_ = text;
    return error(text);
  }
  // "path:line:col" of the first occurrence of `needle` in the last text (1-based, as toml++)
  std::string at(const std::string& needle) const {
    const size_t pos = text_.find(needle);
    EXPECT_NE(pos, std::string::npos) << needle;
    const size_t line_start = text_.rfind('\n', pos);
    const size_t col = line_start == std::string::npos ? pos + 1 : pos - line_start;
    const long line = 1 + std::count(text_.begin(), text_.begin() + pos, '\n');
    return path_ + ":" + std::to_string(line) + ":" + std::to_string(col) + ": ";
  }

  std::string path_, text_;
};

}  // namespace

// the base text of every case is valid, so each error below comes from its one change
TEST_F(SceneErrorsTest, GoodFilesLoad) {
  EXPECT_NO_THROW(loadScene(AMBIENT_SOURCE_DIR "/scenes/beanie_passive.toml"));
  const std::string good = (dir_ / "good.toml").string();
  std::ofstream(good) << kGood;
  EXPECT_NO_THROW(loadScene(good));
}

// unknown keys: position of the key, the section, and the near miss
TEST_F(SceneErrorsTest, UnknownKeyInBeanieSuggests) {
  const std::string e = bad("k = 1.0\n", "k = 1.0\n  mas = 2\n");
  EXPECT_EQ(e.rfind(at("mas = 2"), 0), 0u) << e;
  EXPECT_TRUE(has(e, "unknown key 'mas' in [[beanie]] 1"));
  EXPECT_TRUE(has(e, "(did you mean 'm'?)"));
}

TEST_F(SceneErrorsTest, UnknownKeyInSecondBeanieNamesIt) {
  const std::string e = bad("m = 2.0\n", "m = 2.0\nphii = 3\n");
  EXPECT_EQ(e.rfind(at("phii"), 0), 0u) << e;
  EXPECT_TRUE(has(e, "[[beanie]] 2"));
  EXPECT_TRUE(has(e, "did you mean 'phi'?"));
}

TEST_F(SceneErrorsTest, KeyCaseIsSuggested) {
  const std::string e = bad("M = 1.0", "m = 1.0");
  EXPECT_EQ(e.rfind(at("m = 1.0"), 0), 0u) << e;
  EXPECT_TRUE(has(e, "unknown key 'm' in [platform] (did you mean 'M'?)"));
}

TEST_F(SceneErrorsTest, UnknownSectionSuggests) {
  const std::string e = bad("[simulate]", "[simulte]");
  EXPECT_EQ(e.rfind(at("simulte]"), 0), 0u) << e;
  EXPECT_TRUE(has(e, "'simulte'"));
  EXPECT_TRUE(has(e, "did you mean 'simulate'?"));
}

// a far-off key gets the list of known keys instead of a guess
TEST_F(SceneErrorsTest, FarOffKeyListsKnownKeys) {
  const std::string e = bad("t_end = 10", "t_end = 10\nwhatever = 1");
  EXPECT_EQ(e.rfind(at("whatever"), 0), 0u) << e;
  EXPECT_FALSE(has(e, "did you mean"));
  EXPECT_TRUE(has(e, "known keys:"));
  EXPECT_TRUE(has(e, "rtol"));
}

// wrong types name what was expected and what was found
TEST_F(SceneErrorsTest, WrongTypes) {
  std::string e = bad("m = 1.0", "m = \"heavy\"");
  EXPECT_EQ(e.rfind(at("m = \"heavy\""), 0), 0u) << e;
  EXPECT_TRUE(has(e, "'m' in [[beanie]] 1 must be a number, not a string"));

  e = bad("preset = \"veryfast\"", "preset = 3");
  EXPECT_EQ(e.rfind(at("preset"), 0), 0u) << e;
  EXPECT_TRUE(has(e, "'preset' in [render] must be a string"));

  e = bad("[render]", "[render]\nwidth = 320.5");
  EXPECT_EQ(e.rfind(at("width"), 0), 0u) << e;
  EXPECT_TRUE(has(e, "'width' in [render] must be an integer, not a number"));

  e = bad("[view]", "[view]\noverlay = \"yes\"");
  EXPECT_TRUE(has(e, "'overlay' in [view] must be true or false"));

  text_ = "simulate = 3\n[scene]\n[[beanie]]\n";
  e = error(text_);
  EXPECT_EQ(e.rfind(at("simulate"), 0), 0u) << e;
  EXPECT_TRUE(has(e, "'simulate' must be a table"));
}

// impossible values: masses must be positive, springs non-negative, tolerances in (0, 1)
TEST_F(SceneErrorsTest, ImpossibleValues) {
  struct Case {
    const char *line, *with, *key, *expect;
  };
  const Case cases[] = {
      {"m = 1.0", "m = 0", "m = 0", "'m' in [[beanie]] 1 must be > 0 (got 0)"},
      {"m = 2.0", "m = -2", "m = -2", "'m' in [[beanie]] 2 must be > 0 (got -2)"},
      {"M = 1.0", "M = -1", "M = -1", "'M' in [platform] must be > 0"},
      {"k = 1.0", "k = -0.5", "k = -0.5", "'k' in [[beanie]] 1 must be >= 0 (got -0.5)"},
      {"rtol = 1e-8", "rtol = 0", "rtol", "'rtol' in [simulate] must be > 0"},
      {"rtol = 1e-8", "rtol = -1e-6", "rtol", "'rtol' in [simulate] must be > 0"},
      {"rtol = 1e-8", "rtol = 2", "rtol", "'rtol' in [simulate] must be < 1"},
      {"t_end = 10", "t_end = 0", "t_end", "'t_end' in [simulate] must be > 0"},
      {"m = 1.0", "m = nan", "m = nan", "'m' in [[beanie]] 1 must be finite"},
      {"phi = 1.0", "phi = inf", "phi = inf", "'phi' in [[beanie]] 1 must be finite"},
      {"M = 1.0", "M = -inf", "M = -inf", "'M' in [platform] must be finite"},
      {"[render]", "[render]\nfps = 0", "fps", "'fps' in [render] must be > 0"},
      {"[render]", "[render]\ncrf = 60", "crf", "'crf' in [render] must be between 0 and 51"},
      {"[render]", "[render]\nwidth = 4", "width", "'width' in [render] must be between 16"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.with);
    const std::string e = bad(c.line, c.with);
    EXPECT_EQ(e.rfind(at(c.key), 0), 0u) << e;
    EXPECT_TRUE(has(e, c.expect));
  }
}

// a drive target must be one of the beanies
TEST_F(SceneErrorsTest, TargetBeanieMustExist) {
  std::string e = bad("drive = \"free\"", "drive = \"servo\"\ntarget = 3");
  EXPECT_EQ(e.rfind(at("target"), 0), 0u) << e;
  EXPECT_TRUE(has(e, "'target' in [platform] must be between 1 and 2 (got 3)"));
  e = bad("drive = \"free\"", "drive = \"servo\"\ntarget = 0");
  EXPECT_TRUE(has(e, "(got 0)"));
}

// unknown names of a drive, system, layer or preset list the choices and suggest one
TEST_F(SceneErrorsTest, UnknownChoices) {
  struct Case {
    const char *line, *with, *key, *expect, *hint;
  };
  const Case cases[] = {
      {"drive = \"free\"", "drive = \"sevro\"", "drive", "'drive' in [platform] is 'sevro'",
       "'servo'"},
      {"system = \"beanie\"", "system = \"beany\"", "system", "'system' in [scene] is 'beany'",
       "'beanie'"},
      {"preset = \"veryfast\"", "preset = \"veryfst\"", "preset",
       "'preset' in [render] is 'veryfst'", "'veryfast'"},
      {"layers = [\"platform\", \"beanie\"]", "layers = [\"platform\", \"trial\"]", "layers",
       "unknown layer 'trial' in [view] layers", "'trail'"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.with);
    const std::string e = bad(c.line, c.with);
    EXPECT_EQ(e.rfind(at(c.key), 0), 0u) << e;
    EXPECT_TRUE(has(e, c.expect));
    EXPECT_TRUE(has(e, std::string("did you mean ") + c.hint));
  }
  // the valid choices are listed
  EXPECT_TRUE(has(bad("drive = \"free\"", "drive = \"zzz\""), "'holonomic'"));
}

// structure: the file itself, [scene], at least one beanie
TEST_F(SceneErrorsTest, BrokenStructure) {
  std::string e = bad("m = 2.0", "m = = 2.0");
  EXPECT_TRUE(has(e, path_ + ":14:"));  // the TOML parser's own position

  text_ = "[platform]\nM = 1\n";
  e = error(text_);
  EXPECT_TRUE(has(e, path_));
  EXPECT_TRUE(has(e, "missing [scene]"));

  text_ = "[scene]\nsystem = \"beanie\"\n";
  e = error(text_);
  EXPECT_TRUE(has(e, path_));
  EXPECT_TRUE(has(e, "at least one [[beanie]]"));

  text_ = "[scene]\n[beanie]\nm = 1\n";
  e = error(text_);
  EXPECT_TRUE(has(e, "'beanie' must be an array of tables"));
}

TEST_F(SceneErrorsTest, MissingFileNamesIt) {
  const std::string missing = (dir_ / "nope.toml").string();
  try {
    loadScene(missing);
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_TRUE(has(std::string(e.what()), missing + ": cannot open"));
  }
}

// keys of the other system are unknown here
TEST_F(SceneErrorsTest, VortexSectionInBeanieScene) {
  const std::string e = bad("[simulate]", "[body]\nR = 1\n[simulate]");
  EXPECT_EQ(e.rfind(at("body]"), 0), 0u) << e;
  EXPECT_TRUE(has(e, "'body'"));
}

// --set errors name the option, never a file position
TEST_F(SceneErrorsTest, SetWithoutEquals) {
  const std::string e = error(kGood, {"platform.M2.5"});
  EXPECT_EQ(e.rfind("--set platform.M2.5: ", 0), 0u) << e;
  EXPECT_TRUE(has(e, "key=value"));
}

TEST_F(SceneErrorsTest, SetNeedsSection) {
  EXPECT_EQ(error(kGood, {"M=2"}).rfind("--set M=2: ", 0), 0u);
}

TEST_F(SceneErrorsTest, SetBeanieIndexOutOfRange) {
  std::string e = error(kGood, {"beanie.3.m=1"});
  EXPECT_EQ(e.rfind("--set beanie.3.m=1: ", 0), 0u) << e;
  EXPECT_TRUE(has(e, "no [[beanie]] 3 (the scene has 2)"));
  e = error(kGood, {"beanie.0.m=1"});
  EXPECT_EQ(e.rfind("--set beanie.0.m=1: ", 0), 0u) << e;
  e = error(kGood, {"beanie.m=1"});
  EXPECT_EQ(e.rfind("--set beanie.m=1: ", 0), 0u) << e;
  EXPECT_TRUE(has(e, "beanie.1.m"));
}

// an index too long for any integer is past the end like any other (it once escaped as
// std::out_of_range from std::stoul instead of a SceneError)
TEST_F(SceneErrorsTest, SetHugeBeanieIndex) {
  const std::string e = error(kGood, {"beanie.99999999999999999999999.m=1"});
  EXPECT_EQ(e.rfind("--set beanie.99999999999999999999999.m=1: ", 0), 0u) << e;
  EXPECT_TRUE(has(e, "no [[beanie]] 99999999999999999999999 (the scene has 2)"));
}

TEST_F(SceneErrorsTest, SetUnknownKeySuggests) {
  const std::string e = error(kGood, {"platform.omgea=2"});
  EXPECT_EQ(e.rfind("--set platform.omgea=2: ", 0), 0u) << e;
  EXPECT_TRUE(has(e, "unknown key 'omgea' in [platform] (did you mean 'omega'?)"));
}

TEST_F(SceneErrorsTest, SetUnknownBeanieKeySuggests) {
  const std::string e = error(kGood, {"beanie.2.phj=0.5"});
  EXPECT_EQ(e.rfind("--set beanie.2.phj=0.5: ", 0), 0u) << e;
  EXPECT_TRUE(has(e, "[[beanie]] 2 (did you mean 'phi'?)"));
}

TEST_F(SceneErrorsTest, SetUnknownSectionSuggests) {
  const std::string e = error(kGood, {"platfrom.M=2"});
  EXPECT_EQ(e.rfind("--set platfrom.M=2: ", 0), 0u) << e;
  EXPECT_TRUE(has(e, "did you mean 'platform'?"));
}

TEST_F(SceneErrorsTest, SetBadValues) {
  std::string e = error(kGood, {"platform.M=heavy"});
  EXPECT_EQ(e.rfind("--set platform.M=heavy: ", 0), 0u) << e;
  EXPECT_TRUE(has(e, "'M' in [platform] must be a number, not a string"));
  e = error(kGood, {"beanie.2.m=-1"});
  EXPECT_EQ(e.rfind("--set beanie.2.m=-1: ", 0), 0u) << e;
  EXPECT_TRUE(has(e, "must be > 0"));
  e = error(kGood, {"simulate.rtol=nan"});
  EXPECT_EQ(e.rfind("--set simulate.rtol=nan: ", 0), 0u) << e;
  EXPECT_TRUE(has(e, "finite"));
  e = error(kGood, {"render.preset=veryfst"});
  EXPECT_EQ(e.rfind("--set render.preset=veryfst: ", 0), 0u) << e;
  EXPECT_TRUE(has(e, "did you mean 'veryfast'?"));
}

// an override of one key leaves file positions of the others intact
TEST_F(SceneErrorsTest, FileErrorStillLocatedWithSets) {
  text_ = std::string(kGood) + "[sweep]\nT = -1\nparameter = \"platform.M\"\nvalues = [1]\n";
  const std::string e = error(text_, {"platform.M=2"});
  EXPECT_EQ(e.rfind(at("T = -1"), 0), 0u) << e;
}

// an [[array]] that the file lacks cannot be indexed by --set
TEST_F(SceneErrorsTest, SetIndexIntoMissingArray) {
  const std::string e = error("[scene]\nsystem = \"vortex\"\n", {"vortex.1.x=2"});
  EXPECT_EQ(e.rfind("--set vortex.1.x=2: ", 0), 0u) << e;
  EXPECT_TRUE(has(e, "no [[vortex]] 1"));
}

// sizes that multiply are refused at their key, naming the limit (scene/limits.h): frames where
// frames are made (SpecUse::Frames: render, view, serve)
TEST_F(SceneErrorsTest, FrameCountLimit) {
  const auto frames = ambient::scene::SpecUse::Frames;
  std::string e = error(kGood, {"render.duration=999999"}, frames);
  EXPECT_EQ(e.rfind("--set render.duration=999999: ", 0), 0u) << e;
  EXPECT_TRUE(has(e, "29999971 frames at 30 fps, more than the 100000 frames ambient renders")) << e;
  // beyond any frame rate, the time's own bound (for every use)
  e = error(kGood, {"render.duration=99999999999", "render.fps=1e-9"});
  EXPECT_TRUE(has(e, "'duration' in [render] must be at most 1e6 (got 1e+11)")) << e;
  // the limit itself passes: 3333 s at 30 fps is 99991 frames
  std::ofstream(file("ok.toml")) << kGood;
  EXPECT_NO_THROW(loadScene(file("ok.toml"), {"render.duration=3333"}, frames));
  e = error(kGood, {"render.fps=240", "simulate.t_end=1000"}, frames);
  EXPECT_TRUE(has(e, "[simulate] t_end = 1000 s plays as 240001 frames at 240 fps")) << e;
  EXPECT_TRUE(has(e, "set 'duration' in [render]")) << e;
}

// a table of a long run (simulate, sweep) makes no frames: no frame limit
TEST_F(SceneErrorsTest, NoFrameLimitForData) {
  std::ofstream(file("long.toml")) << kGood;
  // (1e6 s, the bound of every time, is 3e7 frames at 30 fps: far past the frame limit)
  const auto spec = loadScene(file("long.toml"), {"simulate.t_end=8000", "render.sweep_seconds=1e6"});
  EXPECT_EQ(spec.simulate.t_end, 8000);
  EXPECT_EQ(spec.render.sweep_seconds, 1e6);
}

TEST_F(SceneErrorsTest, SweepPointLimit) {
  const std::string sweep = std::string(kGood) + "[sweep]\nparameter = \"platform.M\"\n";
  std::string e = error(sweep + "linspace = [1, 2, 10001]\n");
  EXPECT_TRUE(has(e, "'linspace' in [sweep] has 10001 points, more than the 10000 a sweep may have"));
  e = error(sweep + "logspace = [0, 1, 1e300]\n");
  EXPECT_TRUE(has(e, "has over 1e9 points")) << e;
}

TEST_F(SceneErrorsTest, VortexCountLimit) {
  std::string text = "[scene]\nsystem = \"vortex\"\n";
  for (int i = 0; i < 2001; ++i) text += "[[vortex]]\nx = " + std::to_string(3 + i) + "\n";
  std::string e = error(text);
  EXPECT_TRUE(has(e, "2001 [[vortex]] entries, more than the 2000 a scene may start with")) << e;
  EXPECT_TRUE(has(e, "bad.toml:3:")) << e;  // at the first [[vortex]]
  e = error("[scene]\nsystem = \"vortex\"\n[ejection]\ncount = 2001\n");
  EXPECT_TRUE(has(e, "'count' in [ejection] must be between 0 and 2000 (got 2001)")) << e;
}

// suggestions: typos and long forms of short keys, never an unrelated key
TEST(SuggestKey, NearMissesOnly) {
  using ambient::scene::suggestKey;
  const std::vector<std::string> platform = {"M",      "drive", "amplitude", "omega",
                                             "target", "K",     "c"};
  EXPECT_EQ(suggestKey("omgea", platform), "omega");
  EXPECT_EQ(suggestKey("amplitud", platform), "amplitude");
  EXPECT_EQ(suggestKey("mass", platform), "M");
  EXPECT_EQ(suggestKey("tragte", platform), "target");
  EXPECT_EQ(suggestKey("xyzzy", platform), "");
  EXPECT_EQ(suggestKey("frequency", platform), "");
  EXPECT_EQ(suggestKey("z", platform), "");
  const std::vector<std::string> beanie = {"m", "B", "C", "a", "k", "theta", "thetad", "phi"};
  EXPECT_EQ(suggestKey("mas", beanie), "m");
  EXPECT_EQ(suggestKey("thetadot", beanie), "thetad");
  EXPECT_EQ(suggestKey("masses", beanie), "");
  EXPECT_EQ(suggestKey("beany", {"beanie", "vortex"}), "beanie");
}
