include(GoogleTest)
find_package(GTest REQUIRED)

# one test executable per *_test.cpp, so a broken file never blocks the others;
# every test in a folder carries that folder's ctest label
function(ambient_test_folder folder label)
  file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  foreach(source ${test_sources})
    get_filename_component(name ${source} NAME_WE)
    add_executable(${name} ${source})
    ambient_warnings(${name})
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE
      AMBIENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" AMBIENT_BINARY_DIR="${PROJECT_BINARY_DIR}")
    gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
  endforeach()
endfunction()

ambient_test_folder(unit unit ambient_systems ambient_viz ambient_scene ambient_sim ambient_image)
ambient_test_folder(render render ambient_systems ambient_render ambient_vector ambient_viz ambient_image ambient_imgui_gl3)
ambient_test_folder(vector vector ambient_systems ambient_vector ambient_viz ambient_image)
# the study layer without the CLI: systems, animations, the pipeline, the bench stages
ambient_test_folder(study study ambient_bench ambient_study ambient_image)
ambient_test_folder(video video ambient_bench ambient_output ambient_image PkgConfig::LIBAV)

include(golden/golden.cmake)
include(cli/cli.cmake)
include(cluster/cluster.cmake)
ambient_test_folder(viewer viewer ambient_viewer)
# the session's core alone (no ImGui, no GL): its tests link it and nothing of the view, and
# its sources are checked for ImGui and GL includes
ambient_test_folder(session_core viewer ambient_session_core)
add_test(NAME session_core_has_no_gl COMMAND ${CMAKE_COMMAND} "-DSOURCES=${AMBIENT_SESSION_CORE_SOURCES}"
         -DSRC=${PROJECT_SOURCE_DIR}/src -P ${CMAKE_CURRENT_SOURCE_DIR}/session_core/no_gl.cmake)
set_tests_properties(session_core_has_no_gl PROPERTIES LABELS "unit;viewer")
# the runtime both front-ends share: the inbox, the session thread and its loop (needs GL)
ambient_test_folder(frontend viewer ambient_frontend)
# `ambient serve`: its pieces without a network, then the server in chromium and under abuse
ambient_test_folder(web serve ambient_web ambient_output PkgConfig::LIBAV)
include(browser/browser.cmake)
