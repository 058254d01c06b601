# libFuzzer targets (AMBIENT_FUZZ=ON, clang++): one line per target,
#   ambient_fuzz(NAME source.cpp libraries...)
# builds fuzz_NAME from tests/fuzz/source.cpp; its seeds live in tests/fuzz/corpus/NAME/ and any
# input that once crashed it in tests/fuzz/regressions/NAME/ (replayed by fuzz_regression_test).
# Run one with scripts/fuzz NAME SECONDS; see docs/testing.md, "Fuzzing".
set(ambient_fuzz_dir ${CMAKE_CURRENT_LIST_DIR})
function(ambient_fuzz name source)
  add_executable(fuzz_${name} ${ambient_fuzz_dir}/${source})
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${ambient_fuzz_dir})
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endfunction()

ambient_fuzz(scene scene_fuzz.cpp ambient_systems ambient_scene)
ambient_fuzz(png png_fuzz.cpp ambient_image)
ambient_fuzz(scene_events scene_events_fuzz.cpp ambient_systems ambient_scene ambient_sim)
# the parser alone (no session, no network): its one source file
ambient_fuzz(serve_messages serve_messages_fuzz.cpp)
target_sources(fuzz_serve_messages PRIVATE ${PROJECT_SOURCE_DIR}/src/web/messages.cpp)
# the checks of a request's headers and target (no network)
ambient_fuzz(serve_request serve_request_fuzz.cpp)
target_sources(fuzz_serve_request PRIVATE ${PROJECT_SOURCE_DIR}/src/web/access.cpp ${PROJECT_SOURCE_DIR}/src/web/request_guard.cpp
               ${PROJECT_SOURCE_DIR}/src/web/url_text.cpp)
# a live session (off-screen, OSMesa) edited through the page's message parser
ambient_fuzz(session_edit session_edit_fuzz.cpp ambient_viewer)
target_sources(fuzz_session_edit PRIVATE ${PROJECT_SOURCE_DIR}/src/web/messages.cpp)
target_compile_definitions(fuzz_session_edit PRIVATE AMBIENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
