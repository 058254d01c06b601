# the CLI: ambient render|simulate|sweep|view|serve|compare|bench
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(ambient ${app_sources})
ambient_warnings(ambient)
target_include_directories(ambient PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(ambient PRIVATE AMBIENT_VERSION="${PROJECT_VERSION}")
target_link_libraries(ambient PRIVATE ambient_web ambient_window ambient_viewer ambient_bench_view ambient_bench ambient_pipeline ambient_systems ambient_study ambient_output ambient_render ambient_vector ambient_viz ambient_scene
                      ambient_image ambient_sim CLI11::CLI11 Threads::Threads)
set_target_properties(ambient PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
