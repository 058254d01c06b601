// Every seed and every once-crashing input of the session_edit fuzz target (tests/fuzz/corpus/
// session_edit/, tests/fuzz/regressions/session_edit/) through the target's own body: each
// edit is taken or refused, the frames after it are drawn, nothing throws or crashes. Here and
// not in tests/unit/fuzz_regression_test.cpp: a session renders (OSMesa) and parses as the
// server does. See docs/testing.md, "Fuzzing".
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "fuzz/session_edit_input.h"

namespace fs = std::filesystem;

TEST(FuzzRegressions, SessionEditInputsAreTakenOrRefusedAndDrawn) {
  const fs::path fuzz = fs::path(AMBIENT_SOURCE_DIR) / "tests" / "fuzz";
  size_t inputs = 0;
  for (const char* kind : {"corpus", "regressions"}) {
    const fs::path dir = fuzz / kind / "session_edit";
    if (!fs::is_directory(dir)) continue;
    for (const auto& entry : fs::directory_iterator(dir)) {
      std::ifstream in(entry.path(), std::ios::binary);
      const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
      EXPECT_NO_THROW(ambient::fuzz::runSessionEdits(bytes)) << entry.path();
      ++inputs;
    }
  }
  EXPECT_GE(inputs, 20u) << "the committed session_edit seeds are missing";
}
