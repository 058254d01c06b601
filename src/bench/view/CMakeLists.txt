# `ambient bench view`: the interactive session's frame rate and edit latency. A folder of its
# own because it drives the viewer, a layer above the other benchmarks
ambient_layer(ambient_bench_view)
target_link_libraries(ambient_bench_view PUBLIC ambient_viewer)
