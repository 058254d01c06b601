# the study layer: runs, animations, timeline, samplers, figures, sweeps and the render
# pipeline, for any front-end (the CLI, a viewer) and for tests without one
ambient_layer(ambient_study)
target_link_libraries(ambient_study PUBLIC ambient_output ambient_render ambient_viz ambient_scene
                      ambient_image ambient_sim Threads::Threads)
