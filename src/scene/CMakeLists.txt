# TOML scene files -> validated specs -> sim models
ambient_layer(ambient_scene)
target_link_libraries(ambient_scene PUBLIC ambient_sim tomlplusplus::tomlplusplus)
