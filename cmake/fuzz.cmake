# AMBIENT_FUZZ=ON (with CMAKE_CXX_COMPILER=clang++): the libFuzzer targets of tests/fuzz/fuzz.cmake.
# Every target of the project is instrumented for coverage and built with ASan + UBSan, so a
# target finds memory errors and undefined behaviour in the layers it links, not only crashes.
# Build a target, not everything: scripts/fuzz does (docs/testing.md, "Fuzzing").
option(AMBIENT_FUZZ "Build the libFuzzer targets (needs clang++)" OFF)
if(AMBIENT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "AMBIENT_FUZZ needs clang++ (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -O1 -g)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(AMBIENT_SANITIZE=1 AMBIENT_FUZZ=1)
endif()
