# the session's core: scene and edits, simulation thread, history, playback, camera, sweep,
# perturbations, reload, scene export; no ImGui and no GL (tests/session_core checks its
# includes, and its tests link this library alone)
set(core_sources camera_control.cpp edits.cpp playback.cpp refusals.cpp run_history.cpp session_core.cpp
    session_core_export.cpp session_core_frames.cpp session_core_input.cpp session_perturb.cpp
    session_sweep.cpp sim_worker.cpp sweep_curve.cpp)
list(TRANSFORM core_sources PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
add_library(ambient_session_core STATIC ${core_sources})
target_include_directories(ambient_session_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
ambient_warnings(ambient_session_core)
target_link_libraries(ambient_session_core PUBLIC ambient_systems ambient_study ambient_viz ambient_scene ambient_sim Threads::Threads)
set(AMBIENT_SESSION_CORE_SOURCES ${core_sources} CACHE INTERNAL "the session core's sources (include check)")

# the view: panels, widget rectangles, ImGui, the off-screen picture, the MP4 export; no
# window-system code (front-ends live beside it)
file(GLOB view_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM view_sources ${core_sources})
add_library(ambient_viewer STATIC ${view_sources})
target_include_directories(ambient_viewer PUBLIC ${PROJECT_SOURCE_DIR}/src)
ambient_warnings(ambient_viewer)
target_link_libraries(ambient_viewer PUBLIC ambient_session_core ambient_study ambient_render ambient_font ambient_output
                      ambient_viz ambient_scene ambient_image ambient_sim PkgConfig::IMGUI Threads::Threads)
