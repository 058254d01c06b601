// Every seed and every once-crashing input of the session_edit fuzz target (tests/fuzz/corpus/
// session_edit/, tests/fuzz/regressions/session_edit/) through the target's own body: each
// edit is taken or refused, the frames after it are drawn, nothing throws or crashes. Here and
// not in tests/unit/fuzz_regression_test.cpp: a session renders (OSMesa) and parses as the
// server does. See docs/testing.md, "Fuzzing".
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "fuzz/fuzz_inputs.h"
#include "fuzz/session_edit_input.h"

namespace fs = std::filesystem;

TEST(FuzzRegressions, SessionEditInputsAreTakenOrRefusedAndDrawn) {
  size_t inputs = 0;
  for (const fs::path& f : ambient::fuzz::inputsOf("session_edit")) {
    EXPECT_NO_THROW(ambient::fuzz::runSessionEdits(ambient::fuzz::bytesOf(f))) << f;
    ++inputs;
  }
  EXPECT_GE(inputs, 20u) << "the committed session_edit seeds are missing";
}
