# the study layer: runs, animations, timeline, samplers, figures and sweeps, for any
# front-end (the CLI, a viewer) and for tests without one; no GL (the render pipeline is
# src/pipeline/, above it)
ambient_layer(ambient_study)
target_link_libraries(ambient_study PUBLIC ambient_viz ambient_scene ambient_image ambient_sim Threads::Threads)
