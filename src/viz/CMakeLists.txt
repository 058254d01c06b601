# state -> Frame (plain data), no GL
ambient_layer(ambient_viz)
target_link_libraries(ambient_viz PUBLIC ambient_scene ambient_sim)
