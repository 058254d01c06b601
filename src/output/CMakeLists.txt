# frame sinks: PNG file, PNG sequence, MP4 (libavcodec)
ambient_layer(ambient_output)
target_link_libraries(ambient_output PUBLIC ambient_image Threads::Threads PRIVATE PkgConfig::LIBAV)
