# physics: Eigen only, no GL, no I/O
ambient_layer(ambient_sim)
target_link_libraries(ambient_sim PUBLIC Eigen3::Eigen Threads::Threads)
