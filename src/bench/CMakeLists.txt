# the benchmarks (`ambient bench`): timings printed, never part of the tests; above every
# library layer (the serve benchmark runs a server of web/), below app
ambient_layer(ambient_bench)
target_link_libraries(ambient_bench PUBLIC ambient_pipeline ambient_systems ambient_study ambient_output ambient_render ambient_viz
                      ambient_scene ambient_sim PRIVATE ambient_web PkgConfig::LIBAV)
