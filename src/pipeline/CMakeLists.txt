# the render pipeline: frames from study/ drawn by render/ into output/'s sinks (a still, a PNG
# sequence, an MP4), above study so that study/ itself has no GL
ambient_layer(ambient_pipeline)
target_link_libraries(ambient_pipeline PUBLIC ambient_study ambient_viz ambient_scene
                      PRIVATE ambient_output ambient_render ambient_image ambient_sim Threads::Threads)
