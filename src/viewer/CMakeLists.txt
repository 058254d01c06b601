# the interactive session: scene, simulation thread, history, camera, panels, off-screen
# frames; no window-system code (front-ends live beside it)
ambient_layer(ambient_viewer)
target_link_libraries(ambient_viewer PUBLIC ambient_systems ambient_study ambient_render ambient_font ambient_output ambient_viz ambient_scene
                      ambient_image ambient_sim PkgConfig::IMGUI Threads::Threads)
