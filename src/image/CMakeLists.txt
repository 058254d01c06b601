# RGBA images, PNG read/write, comparison (no GL)
ambient_layer(ambient_image)
target_link_libraries(ambient_image PRIVATE PkgConfig::PNG)
